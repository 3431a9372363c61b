#include "cli/Interrupt.h"

#include <atomic>
#include <csignal>
#include <ctime>

#include <unistd.h>

namespace missionplan::cli {

namespace {

// Only lock-free atomics may be touched from a signal handler.
static_assert(std::atomic<bool>::is_always_lock_free);
std::atomic<bool> g_requested{false};
bool g_tellUser = false;
// When the first SIGINT came (CLOCK_MONOTONIC; clock_gettime is async-signal-safe).
timespec g_first{};

double secondsSinceFirst() noexcept {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    return static_cast<double>(now.tv_sec - g_first.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec - g_first.tv_nsec);
}

extern "C" void onSigint(int) {
    if (g_requested.load()) {
        if (secondsSinceFirst() < 1.0) return;  // the first one's output is on its way
        _exit(130);
    }
    clock_gettime(CLOCK_MONOTONIC, &g_first);
    g_requested.store(true);
    if (g_tellUser) {
        static const char msg[] = "\ninterrupted: finishing with the best plan so far (Ctrl-C again to quit)\n";
        const ssize_t ignored = write(STDERR_FILENO, msg, sizeof msg - 1);
        (void)ignored;
    }
}

}  // namespace

void installInterruptHandler() {
    g_requested = false;
    g_tellUser = isatty(STDERR_FILENO) != 0;
    struct sigaction sa {};
    sa.sa_handler = onSigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
}

void removeInterruptHandler() {
    struct sigaction sa {};
    sa.sa_handler = SIG_DFL;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
}

bool interruptRequested() noexcept { return g_requested.load(); }

}  // namespace missionplan::cli
