#include "interruption.h"

#include <atomic>
#include <csignal>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace holes3d::cli {

namespace {

// The handler may only touch lock-free atomics and fixed storage: the paths live in a static
// table whose slots are filled once and never reused, so that a handler running on another
// thread never reads a slot being rewritten.
constexpr std::size_t slot_count = 256;
constexpr std::size_t path_capacity = 4096;

struct Slot
{
  char path[path_capacity];
  bool is_directory;
  std::atomic<bool> armed;
};

Slot slots[slot_count];
std::atomic<std::size_t> slots_used{0};
std::atomic<int> deferrals{0};
std::atomic<int> pending_signal{0};

static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free &&
                  std::atomic<std::size_t>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

// deferrals once end_run has claimed the process: no deferral starts any more.
constexpr int ending = std::numeric_limits<int>::min() / 2;

// Async-signal-safe: unlink, rmdir.
void remove_registered() noexcept
{
  const std::size_t used = slots_used.load();
  for (std::size_t pass = 0; pass < 2; ++pass) // files, then the (now empty) directories
    for (std::size_t i = 0; i < used; ++i)
      if (slots[i].armed.load() && slots[i].is_directory == (pass == 1)) {
        if (pass == 0)
          ::unlink(slots[i].path);
        else
          ::rmdir(slots[i].path);
      }
}

// Async-signal-safe: unlink, rmdir, write, signal, raise.
void remove_and_die(int signal_number)
{
  remove_registered();
  constexpr char message[] = "holes3d: interrupted\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, sizeof message - 1);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

extern "C" void on_interruption(int signal_number)
{
  if (deferrals.load() > 0) {
    pending_signal.store(signal_number);
    return;
  }
  remove_and_die(signal_number);
}

} // namespace

void install_interruption_handlers()
{
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_interruption;
  sigemptyset(&action.sa_mask);
  // One cleanup at a time: the other signal waits.
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which the writer reports
  // and cleans up after, instead of killing the process among its temporaries.
  std::signal(SIGXFSZ, SIG_IGN);
}

Removed_on_interruption::Removed_on_interruption(const std::string& path, Kind kind)
{
  if (path.size() >= path_capacity)
    throw std::logic_error("Removed_on_interruption: path too long: " + path);
  slot_ = slots_used.load();
  if (slot_ == slot_count)
    throw std::logic_error("Removed_on_interruption: more than " + std::to_string(slot_count) +
                           " paths registered");
  Slot& slot = slots[slot_];
  std::memcpy(slot.path, path.c_str(), path.size() + 1);
  slot.is_directory = kind == Kind::directory;
  slot.armed.store(true);
  // Published after the slot is complete: the handler reads only slots below slots_used.
  slots_used.store(slot_ + 1);
}

void Removed_on_interruption::release() noexcept
{
  if (!released_)
    slots[slot_].armed.store(false);
  released_ = true;
}

bool end_run(int status, const std::string& message) noexcept
{
  int expected = 0;
  if (!deferrals.compare_exchange_strong(expected, ending))
    return false;
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message.data(), message.size());
  remove_registered();
  ::_exit(status);
}

Interruption_deferred::Interruption_deferred()
{
  // end_run is removing the outputs and ending the process: nothing more may be published.
  if (deferrals.fetch_add(1) < 0)
    for (;;)
      ::pause();
}

Interruption_deferred::~Interruption_deferred()
{
  if (deferrals.fetch_sub(1) == 1)
    if (const int signal_number = pending_signal.exchange(0))
      remove_and_die(signal_number);
}

} // namespace holes3d::cli
