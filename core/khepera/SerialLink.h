#pragma once
// A real (or emulated) Khepera I/II on a serial port, behind the RobotLink interface.
// Line: 8 data bits, no parity, 2 stop bits, no flow control; 9600, 19200, 38400 (default, the
// paper's mode 3), 57600 or 115200 baud. DTR/RTS are asserted when the device allows it; a
// pseudo-terminal does not, and that is not an error. Non-blocking: commands are written and
// replies collected from readyRead through the pure khepera::LineSplitter / parseReply, one
// command in flight at a time. Each command waits `timeoutMs` (default 0.5 s) for its reply and
// is sent again up to `retries` times (default 3) on a timeout or a bad reply; then the
// operation fails with a typed error and a message naming the device, the command and what came
// back. A device that vanishes (unplugged, emulator killed) fails with DeviceLost and closes.
// Lives in one thread (the GUI thread is fine); not thread-safe.
#include <QByteArray>
#include <QList>
#include <QStringList>
#include <QTimer>
#include <deque>

#include "khepera/Protocol.h"
#include "khepera/RobotLink.h"

class QSerialPort;

namespace arbib {

struct SerialLinkParams {
    QString device;  ///< a port name from availablePorts() or a typed path (/dev/ttyUSB0, a pty)
    qint32 baudRate = 38400;
    int timeoutMs = 500;  ///< per attempt
    int retries = 3;      ///< extra attempts after the first
    khepera::LineEnd lineEnd = khepera::LineEnd::Lf;
};

class SerialLink : public RobotLink {
    Q_OBJECT
public:
    explicit SerialLink(const SerialLinkParams& params, QObject* parent = nullptr);
    /// Closes the link, sending D,0,0 first when it still works.
    ~SerialLink() override;

    /// 9600, 19200, 38400, 57600, 115200.
    static QList<qint32> supportedBaudRates();
    static bool isSupportedBaudRate(qint32 baud);
    /// Serial ports the system lists (system locations such as /dev/ttyUSB0). Pseudo-terminals
    /// are not listed: let the user type a path as well.
    static QStringList availablePorts();

    const SerialLinkParams& params() const { return params_; }
    /// Takes effect at the next open().
    void setParams(const SerialLinkParams& params) { params_ = params; }

    QString description() const override;
    bool isOpen() const override;
    bool isBusy() const override { return inFlight_ || !queue_.empty(); }
    /// Opens and configures the port, then sends B: opened("BIOS x, protocol y") on a valid
    /// reply, failed(OpenFailed | Timeout | ...) otherwise (the port is then closed again).
    void open() override;
    void close() override;
    void requestSensors(bool odometry) override;
    void setSpeeds(int leftUnits, int rightUnits) override;
    void stopMotors() override;

signals:
    /// Every command line written and every reply line received (without line ends), for a
    /// traffic view or a debug log.
    void lineSent(const QByteArray& line);
    void lineReceived(const QByteArray& line);

private:
    enum class Purpose { Open, Sensors, Speeds, Stop };
    struct Transaction {
        khepera::Command command;
        QByteArray bytes;
        Purpose purpose;
        std::uint64_t group;
        int left = 0;
        int right = 0;
    };

    void enqueue(khepera::Command c, QByteArray bytes, Purpose p, std::uint64_t group, int l = 0,
                 int r = 0);
    void sendFront();
    void onReadyRead();
    void onTimeout();
    void onPortError(int error);
    void handleLine(const khepera::Line& line);
    void retryOrFail(LinkError error, const QString& detail);
    void complete(const khepera::Reply& reply);
    void fail(LinkError error, const QString& message);
    void failLater(LinkError error, const QString& message);
    void writeLine(const QByteArray& bytes);

    SerialLinkParams params_;
    QSerialPort* port_;
    QTimer timeout_;
    khepera::LineSplitter splitter_;
    std::deque<Transaction> queue_;  ///< front() is in flight when inFlight_
    bool inFlight_ = false;
    int attempt_ = 0;
    bool opening_ = false;
    bool configuring_ = false;  ///< modem-line errors are expected then (ptys)
    bool ready_ = false;        ///< opened and identified
    std::uint64_t activeGroup_ = 0;
    std::uint64_t nextGroup_ = 1;
    RobotReading reading_;
};

}  // namespace arbib
