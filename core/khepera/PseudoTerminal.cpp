#include "khepera/PseudoTerminal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace arbib {

namespace {
QString systemError(const char* what) {
    return QStringLiteral("%1: %2").arg(QLatin1String(what),
                                        QString::fromLocal8Bit(std::strerror(errno)));
}
}  // namespace

PseudoTerminal::~PseudoTerminal() {
    close();
}

bool PseudoTerminal::open(QString* error) {
    close();
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0) {
        *error = systemError("posix_openpt");
        return false;
    }
    if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
        *error = systemError("grantpt/unlockpt");
        close();
        return false;
    }
    const char* name = ::ptsname(master_);
    if (name == nullptr) {
        *error = systemError("ptsname");
        close();
        return false;
    }
    slavePath_ = QString::fromLocal8Bit(name);
    slaveHold_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slaveHold_ < 0) {
        *error = systemError("open slave");
        close();
        return false;
    }
    termios t{};
    if (::tcgetattr(slaveHold_, &t) == 0) {
        ::cfmakeraw(&t);
        ::tcsetattr(slaveHold_, TCSANOW, &t);
    }
    const int flags = ::fcntl(master_, F_GETFL);
    ::fcntl(master_, F_SETFL, flags | O_NONBLOCK);
    return true;
}

bool PseudoTerminal::linkAt(const QString& path, QString* error) {
    const QByteArray p = path.toLocal8Bit();
    struct stat st {};
    if (::lstat(p.constData(), &st) == 0) {
        if (!S_ISLNK(st.st_mode)) {
            *error = QStringLiteral("%1 exists and is not a symlink; not replacing it").arg(path);
            return false;
        }
        ::unlink(p.constData());
    }
    if (::symlink(slavePath_.toLocal8Bit().constData(), p.constData()) != 0) {
        *error = QStringLiteral("cannot create the symlink %1: %2")
                     .arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    linkPath_ = path;
    return true;
}

void PseudoTerminal::close() {
    if (!linkPath_.isEmpty()) {
        // Only remove the link if it still points at our slave (another emulator may own it now).
        char target[4096];
        const QByteArray p = linkPath_.toLocal8Bit();
        const ssize_t n = ::readlink(p.constData(), target, sizeof target - 1);
        if (n > 0) {
            target[n] = '\0';
            if (QString::fromLocal8Bit(target) == slavePath_)
                ::unlink(p.constData());
        }
        linkPath_.clear();
    }
    if (slaveHold_ >= 0)
        ::close(slaveHold_);
    if (master_ >= 0)
        ::close(master_);
    slaveHold_ = -1;
    master_ = -1;
    slavePath_.clear();
}

}  // namespace arbib
