#pragma once
// A POSIX pseudo-terminal pair for the virtual Khepera (arbib emulate) and the link tests: the
// program holds the master side; clients open the slave side (or a symlink to it) as a serial
// port. The slave is put in raw mode (no echo, no CR/LF translation) and kept open by this object
// as well, so the master never sees a hang-up when a client disconnects and a new client can
// connect at any time. Linux/POSIX only (posix_openpt).
#include <QString>

namespace arbib {

class PseudoTerminal {
public:
    PseudoTerminal() = default;
    /// Closes both sides and removes the symlink made by linkAt().
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal&) = delete;
    PseudoTerminal& operator=(const PseudoTerminal&) = delete;

    /// Opens a new pair (master non-blocking). False with a message in `error` on failure.
    bool open(QString* error);
    /// Makes `path` a symlink to the slave. Replaces an existing symlink; refuses to replace
    /// any other file.
    bool linkAt(const QString& path, QString* error);
    void close();

    bool isOpen() const { return master_ >= 0; }
    int masterFd() const { return master_; }
    /// /dev/pts/N
    const QString& slavePath() const { return slavePath_; }
    const QString& linkPath() const { return linkPath_; }

private:
    int master_ = -1;
    int slaveHold_ = -1;
    QString slavePath_;
    QString linkPath_;
};

}  // namespace arbib
