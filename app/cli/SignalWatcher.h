#pragma once
// SIGINT / SIGTERM as a Qt signal, so a command can stop its robot (D,0,0) and exit cleanly
// instead of dying mid-exchange. The handler only writes the signal number to a socket pair (the
// one async-signal-safe way out of a handler); a QSocketNotifier turns it into signalled() in the
// event loop. One watcher at a time; the previous handlers are restored on destruction.
#include <QObject>
#include <QSocketNotifier>
#include <memory>

namespace arbib::cli {

class SignalWatcher : public QObject {
    Q_OBJECT
public:
    explicit SignalWatcher(QObject* parent = nullptr);
    ~SignalWatcher() override;
    /// The last signal received, 0 if none.
    int lastSignal() const { return last_; }
    /// 128 + signal number, the shell's convention for "ended by this signal".
    int exitStatus() const { return 128 + last_; }

signals:
    void signalled(int signalNumber);

private:
    void onReadable();
    std::unique_ptr<QSocketNotifier> notifier_;
    int last_ = 0;
};

}  // namespace arbib::cli
