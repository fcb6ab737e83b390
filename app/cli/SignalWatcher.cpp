#include "cli/SignalWatcher.h"

#include <sys/socket.h>
#include <unistd.h>

#include <csignal>

namespace arbib::cli {

namespace {
// Signal handlers can reach only globals; these are the write and read ends of the socket pair.
int g_fds[2] = {-1, -1};
struct sigaction g_oldInt {};
struct sigaction g_oldTerm {};

void onSignal(int signo) {
    const unsigned char b = static_cast<unsigned char>(signo);
    const ssize_t n = ::write(g_fds[0], &b, 1);
    (void)n;
}
}  // namespace

SignalWatcher::SignalWatcher(QObject* parent) : QObject(parent) {
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_fds) != 0)
        return;
    notifier_ = std::make_unique<QSocketNotifier>(g_fds[1], QSocketNotifier::Read);
    connect(notifier_.get(), &QSocketNotifier::activated, this, &SignalWatcher::onReadable);
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &g_oldInt);
    sigaction(SIGTERM, &sa, &g_oldTerm);
}

SignalWatcher::~SignalWatcher() {
    if (g_fds[0] < 0)
        return;
    sigaction(SIGINT, &g_oldInt, nullptr);
    sigaction(SIGTERM, &g_oldTerm, nullptr);
    notifier_.reset();
    ::close(g_fds[0]);
    ::close(g_fds[1]);
    g_fds[0] = g_fds[1] = -1;
}

void SignalWatcher::onReadable() {
    unsigned char b = 0;
    if (::read(g_fds[1], &b, 1) == 1) {
        last_ = b;
        emit signalled(b);
    }
}

}  // namespace arbib::cli
