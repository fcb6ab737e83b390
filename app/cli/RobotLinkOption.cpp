#include "cli/RobotLinkOption.h"

#include <QCommandLineParser>

#include "cli/CliSupport.h"
#include "khepera/RobotLinkSpec.h"
#include "khepera/SerialDialect.h"

namespace arbib::cli {

qint32 baudOption(const QCommandLineParser& p, RobotKind robot) {
    const auto baud = static_cast<qint32>(
        intOption(p, QStringLiteral("baud"), 1, 4000000, SerialDialect(robot).defaultBaud()));
    checkBaudRate(baud, robot);
    return baud;
}

}  // namespace arbib::cli
