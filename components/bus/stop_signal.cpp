#include "components/bus/stop_signal.h"

#include <pthread.h>
#include <signal.h>

namespace hydestoc::bus {
namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);  // our own wake-up at destruction
  return set;
}

}  // namespace

StopSignal::StopSignal(std::function<void()> on_stop) : on_stop_(std::move(on_stop)) {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  waiter_ = std::thread([this, set] {
    int signal = 0;
    while (sigwait(&set, &signal) == 0) {
      if (quitting_.load())
        return;
      if (signal == SIGUSR1)
        continue;
      requested_.store(true);
      if (on_stop_)
        on_stop_();
    }
  });
}

StopSignal::~StopSignal() {
  quitting_.store(true);
  pthread_kill(waiter_.native_handle(), SIGUSR1);
  waiter_.join();
}

}  // namespace hydestoc::bus
