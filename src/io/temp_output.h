// boundlod — output files written atomically (a temporary beside the target, then rename), and
// their removal when the process is interrupted (internal).
//
// Every writer in io/ goes through TempOutput, so an interrupted run leaves either the previous
// file or the complete new one, never a partial one and never a stray temporary:
//   - normal failure: the destructor removes the temporary;
//   - SIGINT / SIGTERM (after remove_temp_outputs_on_signals()): the handler unlinks every live
//     temporary and re-raises the signal with its default action, so the exit status still says
//     "killed by SIGINT".
#pragma once

#include <filesystem>

namespace boundlod::detail {

class TempOutput {
 public:
  // Registers `target`.tmp.<pid> for removal on a signal; nothing is created yet.
  explicit TempOutput(const std::filesystem::path& target);
  ~TempOutput();  // removes the temporary unless commit() succeeded
  TempOutput(const TempOutput&) = delete;
  TempOutput& operator=(const TempOutput&) = delete;

  const std::filesystem::path& path() const { return temp_; }
  // Renames the temporary over the target; InputError (naming the target) on failure.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  int slot_ = -1;  // in the signal handler's registry, or -1 when it was full
  bool committed_ = false;
};

// Installs the SIGINT and SIGTERM handlers described above (the CLI calls this first thing).
void remove_temp_outputs_on_signals();

}  // namespace boundlod::detail
