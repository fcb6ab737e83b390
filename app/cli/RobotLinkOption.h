#pragma once
// The `--baud` option of the commands that drive a robot over a serial link (docs/serial.md);
// `--robot` itself is parsed by khepera/RobotLinkSpec.h, shared with the workbench.
#include <QtGlobal>

#include "robot/RobotKind.h"

class QCommandLineParser;

namespace arbib::cli {

/// --baud for `robot`: its default when unset (38400 Khepera, 115200 e-puck); throws
/// InputError("--baud", ...) listing the robot's rates otherwise.
qint32 baudOption(const QCommandLineParser& p, RobotKind robot);

}  // namespace arbib::cli
