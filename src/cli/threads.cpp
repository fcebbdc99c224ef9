// `--threads N` (cli/threads.h).
#include "cli/threads.h"

namespace boundlod::cli {

void add_threads_option(CLI::App* cmd, int& threads) {
  cmd->add_option("--threads", threads, "Worker threads (0 = all cores); the output does not depend on it")
      ->check(CLI::Range(0, 1024));
}

}  // namespace boundlod::cli
