#pragma once
// What a `--robot` value names, for every program that can drive a real robot (`arbib run`,
// `arbib-workbench`; docs/serial.md): `sim` (the simulated robot), `serial:DEVICE` (a Khepera)
// or `epuck-serial:DEVICE` (an e-puck); and whether a baud rate suits that robot.
#include <QString>

#include "robot/RobotKind.h"

namespace arbib {

struct RobotLinkSpec {
    bool serial = false;  ///< false: the simulated robot (`sim`)
    RobotKind robot = RobotKind::Khepera;
    QString device;
};

/// Parses a --robot value. With `bareDeviceIsKhepera` a value without a prefix (such as
/// `/dev/ttyUSB0`) is a Khepera on that device. Throws InputError("--robot", ...) naming what was
/// expected for anything else and for a prefix without a device.
RobotLinkSpec parseRobotLinkSpec(const QString& value, bool bareDeviceIsKhepera = false);

/// Throws InputError("--baud", ...) listing the robot's rates unless `baud` is one of them.
void checkBaudRate(qint32 baud, RobotKind robot);

}  // namespace arbib
