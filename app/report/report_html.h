// The report's page (docs/cli.md, "The report"): HTML text, numbers as the report writes them,
// figures, the sections with their table of contents and appendix, and the page around them.
#pragma once

#include <string>
#include <vector>

namespace compensim::report {

std::string html_escape(const std::string& text);
/// `v` with `precision` significant digits, "&ndash;" where it is not finite.
std::string number(double v, int precision = 4);
/// "10, 15, 20".
std::string join(const std::vector<double>& values);

struct Figure {
  std::string file;     ///< PNG name inside the report folder
  std::string caption;  ///< HTML
};
std::string figure_html(const Figure& figure);

/// The report's chapters: the page puts a table of contents of them after the summary.
struct Section {
  std::string id, title, html;
};
std::string section_html(const Section& section);
/// The contents: one link per section, the appendix's tables under it.
std::string contents_html(const std::vector<Section>& sections, const std::vector<Section>& tables);
/// The appendix: the detail tables the sections link to, each under its own heading.
std::string appendix_html(const std::vector<Section>& tables);

/// The whole page: its title, the time it was made, what the numbers mean, and `body`.
std::string page(const std::string& title, const std::string& body);

}  // namespace compensim::report
