#include "khepera/RobotLinkSpec.h"

#include <QStringList>

#include "khepera/SerialDialect.h"
#include "khepera/SerialLink.h"
#include "util/InputError.h"

namespace arbib {

RobotLinkSpec parseRobotLinkSpec(const QString& value, bool bareDeviceIsKhepera) {
    RobotLinkSpec spec;
    if (value == QLatin1String("sim"))
        return spec;
    const struct {
        const char* prefix;
        RobotKind robot;
    } kinds[] = {{"serial:", RobotKind::Khepera}, {"epuck-serial:", RobotKind::EPuck}};
    for (const auto& k : kinds) {
        const QString prefix = QLatin1String(k.prefix);
        if (!value.startsWith(prefix))
            continue;
        if (value.size() == prefix.size()) {
            throw InputError(QStringLiteral("--robot"),
                             QStringLiteral("%1 needs a device, e.g. %1%2")
                                 .arg(prefix, k.robot == RobotKind::EPuck
                                                  ? QStringLiteral("/dev/rfcomm0")
                                                  : QStringLiteral("/dev/ttyUSB0")));
        }
        spec.serial = true;
        spec.robot = k.robot;
        spec.device = value.mid(prefix.size());
        return spec;
    }
    if (bareDeviceIsKhepera && !value.isEmpty() && !value.contains(QLatin1Char(':'))) {
        spec.serial = true;
        spec.device = value;
        return spec;
    }
    throw InputError(QStringLiteral("--robot"),
                     QStringLiteral("expected sim, serial:DEVICE or epuck-serial:DEVICE, got '%1'")
                         .arg(value));
}

void checkBaudRate(qint32 baud, RobotKind robot) {
    if (SerialLink::isSupportedBaudRate(baud, robot))
        return;
    QStringList rates;
    for (const qint32 b : SerialLink::supportedBaudRates(robot)) rates << QString::number(b);
    throw InputError(QStringLiteral("--baud"),
                     QStringLiteral("expected %1 for the %2, got '%3'")
                         .arg(rates.join(QStringLiteral(", ")), SerialDialect(robot).robotName())
                         .arg(baud));
}

}  // namespace arbib
