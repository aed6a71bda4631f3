// The report's folder (docs/cli.md, "The report"): built aside, moved into place whole, held
// under a lock, and recognised again by the manifest of its files that it writes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace compensim::report {

/// The file in a report folder that lists the report's other files, one name a line after
/// its first line, kManifestHeading. A folder is a previous report only if it holds this
/// file and nothing that the file does not list.
inline constexpr const char* kManifestName = "compensim-report.manifest";
inline constexpr const char* kManifestHeading = "compensim-report-manifest/1";

/// The report is built in a temporary folder next to DIR and moved into place whole by
/// commit(), so DIR holds one complete report or none, never a mix of two runs or half of one.
/// A lock (flock) on a file beside DIR, `.compensim-lock-HASH`, keeps a second report from
/// writing the same DIR at the same time;
/// it is refused with a message instead. A DIR that holds anything but a previous report is
/// refused (InputError), naming it; a previous report is replaced, and of it only the files its
/// manifest lists are removed.
class ReportFolder {
 public:
  explicit ReportFolder(const std::filesystem::path& requested);
  ~ReportFolder();
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  /// Where the report's files are written until commit().
  const std::filesystem::path& path() const { return stage_; }
  const std::filesystem::path& target() const { return target_; }

  /// Writes the manifest of the files written, then moves the report into place: a missing or
  /// empty DIR is replaced by one rename; a previous report is swapped with the new one in one
  /// step (renameat2 RENAME_EXCHANGE), or, where the file system cannot, moved aside first; the
  /// files its manifest lists are then removed, and its folder with them.
  void commit();

 private:
  void prepare_stage(const std::string& cannot, const std::filesystem::path& parent);
  void lock(const std::string& cannot);
  void release_lock();
  /// The files its manifest lists when DIR holds a previous report; nullopt for a missing or
  /// empty DIR. Throws InputError for a folder that holds anything else.
  std::optional<std::vector<std::string>> previous_report() const;
  void write_manifest() const;
  void remove_old_report(const std::filesystem::path& old, const std::vector<std::string>& files) const;
  void remove_leftovers() const;

  std::filesystem::path target_, stage_;
  std::string lock_path_;
  int lock_fd_ = -1;
};

}  // namespace compensim::report
