#include "report/report_html.h"

#include <cmath>
#include <ctime>
#include <sstream>

namespace compensim::report {

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double v, int precision) {
  if (!std::isfinite(v)) return "&ndash;";
  std::ostringstream out;
  out.precision(precision);
  out << v;
  return out.str();
}

std::string join(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(6);
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  return out.str();
}

std::string figure_html(const Figure& f) {
  return "<figure><img src=\"" + f.file + "\" alt=\"" + f.file + "\"><figcaption>" + f.caption +
         "</figcaption></figure>\n";
}

std::string section_html(const Section& section) {
  return "<section id=\"" + section.id + "\"><h2>" + section.title + "</h2>\n" + section.html +
         "</section>\n";
}

/// The contents: one link per section, the appendix's tables under it.
std::string contents_html(const std::vector<Section>& sections, const std::vector<Section>& tables) {
  std::string html = "<nav><h2>Contents</h2>\n<ol>";
  for (const Section& section : sections)
    html += "<li><a href=\"#" + section.id + "\">" + section.title + "</a></li>";
  html += "<li><a href=\"#appendix\">Appendix: tables</a><ol>";
  for (const Section& table : tables)
    html += "<li><a href=\"#" + table.id + "\">" + table.title + "</a></li>";
  return html + "</ol></li></ol></nav>\n";
}

/// The appendix: the detail tables the sections link to, each under its own heading.
std::string appendix_html(const std::vector<Section>& tables) {
  std::string html = "<section id=\"appendix\"><h2>Appendix: tables</h2>\n";
  for (const Section& table : tables)
    html += "<section id=\"" + table.id + "\"><h3>" + table.title + "</h3>\n" + table.html + "</section>\n";
  return html + "</section>\n";
}

std::string page(const std::string& title, const std::string& body) {
  std::time_t now = std::time(nullptr);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
         "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:2px "
         "8px;text-align:right}"
         "td:first-child,th:first-child{text-align:left}figure{margin:1.5em 0}img{max-width:100%;border:1px "
         "solid #ddd}"
         "figcaption{font-size:0.9em;color:#444}</style></head><body>\n<h1>" +
         html_escape(title) + "</h1>\n<p>Generated " + stamp +
         " by compensim. Relative RMS error = 100&middot;sqrt(mean((q&#770; &minus; q)&sup2;))/|q| "
         "(docs/model.md &sect;4). <em>Chained</em>: the whole three-stage method; <em>stage N "
         "isolated</em>: "
         "that stage "
         "fed the truth of the stages before it. Machine-readable: <a "
         "href=\"results.json\">results.json</a>, "
         "<a href=\"results.csv\">results.csv</a>.</p>\n" +
         body + "</body></html>\n";
}

}  // namespace compensim::report
