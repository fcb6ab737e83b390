#include "khepera/RobotLink.h"

namespace arbib {

QString toString(LinkError e) {
    switch (e) {
        case LinkError::None:
            return QStringLiteral("no error");
        case LinkError::OpenFailed:
            return QStringLiteral("cannot open");
        case LinkError::Timeout:
            return QStringLiteral("no reply");
        case LinkError::Garbage:
            return QStringLiteral("garbage");
        case LinkError::WrongReply:
            return QStringLiteral("wrong reply");
        case LinkError::DeviceLost:
            return QStringLiteral("device lost");
        case LinkError::Busy:
            return QStringLiteral("busy");
        case LinkError::NotOpen:
            return QStringLiteral("not open");
    }
    return {};
}

}  // namespace arbib
