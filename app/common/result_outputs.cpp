#include "common/result_outputs.h"

#include "compensim/file_io.h"

namespace compensim::cli {

void check_outputs(const CliOptions& o) {
  if (o.json_path && *o.json_path != "-") check_writable(*o.json_path);
  if (o.csv_path) check_writable(*o.csv_path);
}

void emit_json(const CliOptions& o, const std::string& text, std::ostream& out) {
  if (!o.json_path) return;
  if (*o.json_path == "-")
    out << text;
  else
    write_file(*o.json_path, text);
}

void emit_csv(const CliOptions& o, const std::string& text) {
  if (o.csv_path) write_file(*o.csv_path, text);
}

}  // namespace compensim::cli
