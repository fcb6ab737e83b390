#pragma once
#include <QDialog>
#include <memory>

#include "khepera/SerialLink.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace arbib {

/// Where the real Khepera is: a serial device (a listed port or any typed path, such as the
/// /tmp/khepera symlink `arbib emulate` makes) and the baud rate. Kept in QSettings under
/// robot/device and robot/baud.
struct RobotConnectionSettings {
    QString device;
    qint32 baudRate = 38400;

    static RobotConnectionSettings load();
    void save() const;
    SerialLinkParams linkParams() const;
};

/// The real-robot connection dialog: the serial port (chosen from QSerialPortInfo's list or
/// typed), the baud rate (9600, 19200, 38400 by default, 57600, 115200), and a Test button
/// that opens the link, sends B and shows the robot's version reply or the error, without
/// blocking the window (the link is asynchronous and gives up after its timeout and retries).
class ConnectionDialog : public QDialog {
    Q_OBJECT
public:
    explicit ConnectionDialog(const RobotConnectionSettings& initial, QWidget* parent = nullptr);
    ~ConnectionDialog() override;

    RobotConnectionSettings settings() const;
    void setSettings(const RobotConnectionSettings& s);

    /// The outcome of the last Test, as shown (empty before the first).
    QString testResult() const;

public slots:
    /// Opens a link with the current settings, sends B, shows the answer, closes again.
    void testConnection();
    void refreshPorts();

private:
    void testEnded(bool ok, const QString& text);

    QComboBox* port_ = nullptr;
    QComboBox* baud_ = nullptr;
    QPushButton* testButton_ = nullptr;
    QLabel* result_ = nullptr;
    std::unique_ptr<SerialLink> testLink_;
};

}  // namespace arbib
