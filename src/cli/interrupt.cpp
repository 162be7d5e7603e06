#include "cli/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace analogies::cli {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void onSignal(int) { g_interrupted.store(true); }

}  // namespace

void installInterruptHandler() {
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGHUP, &action, nullptr);  // a closed terminal: keep what is done, as for SIGTERM
}

bool interrupted() { return g_interrupted.load(); }

}  // namespace analogies::cli
