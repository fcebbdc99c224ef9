// Atomic outputs and the signal-safe registry of their temporaries (io/temp_output.h).
#include "io/temp_output.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <string>
#include <system_error>

#include "boundlod/error.h"

namespace boundlod::detail {
namespace {

// The handler may only call async-signal-safe functions and touch lock-free atomics, so the
// registry is static storage: no allocation, no lock. A slot is claimed (kFree → kWriting), its
// path copied, then published (kLive); the handler unlinks kLive slots only. 64 slots: more than
// the files one command writes at once (lod writes one level at a time).
enum SlotState : int { kFree, kWriting, kLive };
constexpr size_t kSlots = 64;
constexpr size_t kPathBytes = 4096;  // PATH_MAX on Linux

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes] = {};
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads slot states");

std::array<Slot, kSlots> g_slots;

int register_path(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (size_t i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kLive);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_path(int slot) {
  if (slot >= 0) g_slots[static_cast<size_t>(slot)].state.store(kFree);
}

void remove_temps_and_reraise(int signal_number) {
  for (Slot& s : g_slots)
    if (s.state.load() == kLive) ::unlink(s.path);
  // SA_RESETHAND restored the default action; the signal is blocked until we return, then
  // delivered again and ends the process with the status a shell reports as interrupted.
  ::raise(signal_number);
}

}  // namespace

TempOutput::TempOutput(const std::filesystem::path& target) : target_(target), temp_(target) {
  // Same folder as the target so the rename stays on one file system and is atomic.
  temp_ += ".tmp." + std::to_string(::getpid());
  slot_ = register_path(temp_.string());  // before the file exists: a signal can never miss it
}

TempOutput::~TempOutput() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
  unregister_path(slot_);
}

void TempOutput::commit() {
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw InputError(target_.string(), "", "cannot rename temporary file: " + ec.message());
  committed_ = true;
}

void remove_temp_outputs_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_temps_and_reraise;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (int s : {SIGINT, SIGTERM}) ::sigaction(s, &action, nullptr);
}

}  // namespace boundlod::detail
