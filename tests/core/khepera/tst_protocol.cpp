// The Khepera serial protocol: encoding, line splitting on any chunking and line end, and reply
// checks that turn every kind of bad reply into a typed error.
#include <QRandomGenerator>
#include <QtTest>

#include "khepera/Protocol.h"

using namespace arbib::khepera;

Q_DECLARE_METATYPE(arbib::khepera::Command)
Q_DECLARE_METATYPE(arbib::khepera::ProtocolError)

namespace {
QList<QByteArray> splitAll(const QByteArray& stream, const QList<int>& chunkSizes) {
    LineSplitter s;
    QList<QByteArray> lines;
    qsizetype pos = 0;
    int k = 0;
    while (pos < stream.size()) {
        const qsizetype n =
            std::min<qsizetype>(chunkSizes[k++ % chunkSizes.size()], stream.size() - pos);
        s.feed(QByteArrayView(stream).sliced(pos, n));
        pos += n;
        while (s.hasLine()) lines << s.takeLine().bytes;
    }
    return lines;
}
}  // namespace

class TestProtocol : public QObject {
    Q_OBJECT
private slots:
    void encodesCommandsWithOneLineEnd() {
        QCOMPARE(encodeCommand(Command::ReadProximity), QByteArray("N\n"));
        QCOMPARE(encodeCommand(Command::SetSpeed, {5, -3}), QByteArray("D,5,-3\n"));
        QCOMPARE(encodeCommand(Command::SetPid, {3800, 800, 100}, LineEnd::Cr),
                 QByteArray("A,3800,800,100\r"));
        QCOMPARE(encodeCommand(Command::ReadAnalog, {2}, LineEnd::CrLf), QByteArray("I,2\r\n"));
        QCOMPARE(encodeSetSpeed(300, -300), QByteArray("D,127,-127\n"));
    }

    void splitsLinesOnAnyChunkingAndLineEnd_data() {
        QTest::addColumn<QByteArray>("stream");
        QTest::newRow("CRLF") << QByteArray(
            "n,1,2,3,4,5,6,7,8\r\no,500,499,498,497,496,495,494,493\r\nd\r\n");
        QTest::newRow("LF") << QByteArray(
            "n,1,2,3,4,5,6,7,8\no,500,499,498,497,496,495,494,493\nd\n");
        QTest::newRow("CR") << QByteArray(
            "n,1,2,3,4,5,6,7,8\ro,500,499,498,497,496,495,494,493\rd\r");
        QTest::newRow("mixed, blank lines")
            << QByteArray("\r\nn,1,2,3,4,5,6,7,8\n\ro,500,499,498,497,496,495,494,493\r\r\nd\n");
    }
    void splitsLinesOnAnyChunkingAndLineEnd() {
        QFETCH(QByteArray, stream);
        const QList<QByteArray> expected{"n,1,2,3,4,5,6,7,8", "o,500,499,498,497,496,495,494,493",
                                         "d"};
        QCOMPARE(splitAll(stream, {static_cast<int>(stream.size())}), expected);
        QCOMPARE(splitAll(stream, {1}), expected);  // byte by byte
        QCOMPARE(splitAll(stream, {2, 1, 3}), expected);
        QRandomGenerator rng(42);
        for (int trial = 0; trial < 200; ++trial) {
            QList<int> sizes;
            for (int i = 0; i < 16; ++i) sizes << rng.bounded(1, 12);
            QCOMPARE(splitAll(stream, sizes), expected);
        }
    }

    void anOverlongLineIsReportedAndSkipped() {
        LineSplitter s(16);
        s.feed(QByteArray(100, 'x'));
        s.feed("\r\nd\r\n");
        QVERIFY(s.hasLine());
        QVERIFY(s.takeLine().tooLong);
        const Line next = s.takeLine();
        QVERIFY(!next.tooLong);
        QCOMPARE(next.bytes, QByteArray("d"));
        QVERIFY(!s.hasLine());
    }

    void parsesGoodReplies_data() {
        QTest::addColumn<Command>("command");
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<QList<int>>("values");
        const int min = std::numeric_limits<std::int32_t>::min();
        const int max = std::numeric_limits<std::int32_t>::max();
        QTest::newRow("proximity") << Command::ReadProximity << QByteArray("n,0,1023,5,6,7,8,9,10")
                                   << QList<int>{0, 1023, 5, 6, 7, 8, 9, 10};
        QTest::newRow("light") << Command::ReadLight
                               << QByteArray("o,50,500,450,480,499,60,70,1023")
                               << QList<int>{50, 500, 450, 480, 499, 60, 70, 1023};
        QTest::newRow("position counters extremes")
            << Command::ReadPositionCounters << QByteArray("h,-2147483648,2147483647")
            << QList<int>{min, max};
        QTest::newRow("position counters") << Command::ReadPositionCounters
                                           << QByteArray("h,12345,-678") << QList<int>{12345, -678};
        QTest::newRow("speed") << Command::ReadSpeed << QByteArray("e,-10,10")
                               << QList<int>{-10, 10};
        QTest::newRow("speed with spaces and plus")
            << Command::ReadSpeed << QByteArray("e, +3 ,-127") << QList<int>{3, -127};
        QTest::newRow("motion status") << Command::ReadMotionStatus << QByteArray("k,1,0,0,1,0,-3")
                                       << QList<int>{1, 0, 0, 1, 0, -3};
        QTest::newRow("analog") << Command::ReadAnalog << QByteArray("i,512") << QList<int>{512};
        QTest::newRow("set speed") << Command::SetSpeed << QByteArray("d") << QList<int>{};
    }
    void parsesGoodReplies() {
        QFETCH(Command, command);
        QFETCH(QByteArray, line);
        QFETCH(QList<int>, values);
        const Reply r = parseReply(command, line);
        QVERIFY2(r.ok(), qPrintable(r.detail));
        QVERIFY(r.command == command);
        QCOMPARE(r.count, static_cast<int>(values.size()));
        for (int i = 0; i < kMaxValues; ++i) {
            // The values in order; the slots past the count stay 0.
            QCOMPARE(r.values[static_cast<std::size_t>(i)], i < values.size() ? values[i] : 0);
        }
    }

    void parsesVersionReply() {
        const Reply r = parseReply(Command::ReadVersion, "b,5.02,5.01");
        QVERIFY2(r.ok(), qPrintable(r.detail));
        QCOMPARE(r.bios, QByteArray("5.02"));
        QCOMPARE(r.protocol, QByteArray("5.01"));
        QCOMPARE(r.count, 0);
    }

    void rejectsBadReplies_data() {
        QTest::addColumn<Command>("command");
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<ProtocolError>("error");
        QTest::newRow("wrong letter") << Command::ReadProximity << QByteArray("o,1,2,3,4,5,6,7,8")
                                      << ProtocolError::WrongLetter;
        QTest::newRow("upper-case echo")
            << Command::ReadProximity << QByteArray("N") << ProtocolError::WrongLetter;
        QTest::newRow("firmware error")
            << Command::SetSpeed << QByteArray("z,Protocol error") << ProtocolError::WrongLetter;
        QTest::newRow("control bytes")
            << Command::ReadProximity << QByteArray("n,1\x07,2") << ProtocolError::Garbage;
        QTest::newRow("binary noise")
            << Command::ReadLight << QByteArray("\xfe\x13#~") << ProtocolError::Garbage;
        QTest::newRow("no letter")
            << Command::ReadProximity << QByteArray("1,2,3") << ProtocolError::Garbage;
        QTest::newRow("no comma") << Command::ReadProximity << QByteArray("n1,2,3,4,5,6,7,8")
                                  << ProtocolError::Garbage;
        QTest::newRow("not a number")
            << Command::ReadProximity << QByteArray("n,1,2,x,4,5,6,7,8") << ProtocolError::Garbage;
        QTest::newRow("empty field")
            << Command::ReadProximity << QByteArray("n,1,2,,4,5,6,7,8") << ProtocolError::Garbage;
        QTest::newRow("too few") << Command::ReadProximity << QByteArray("n,1,2,3,4,5,6,7")
                                 << ProtocolError::WrongCount;
        QTest::newRow("too many") << Command::ReadProximity << QByteArray("n,1,2,3,4,5,6,7,8,9")
                                  << ProtocolError::WrongCount;
        QTest::newRow("far too many")
            << Command::ReadLight << QByteArray("o,1,2,3,4,5,6,7,8,9,10,11,12")
            << ProtocolError::WrongCount;
        QTest::newRow("values for d")
            << Command::SetSpeed << QByteArray("d,1") << ProtocolError::WrongCount;
        QTest::newRow("missing values")
            << Command::ReadPositionCounters << QByteArray("h") << ProtocolError::WrongCount;
        QTest::newRow("IR above 1023")
            << Command::ReadProximity << QByteArray("n,1,2,3,1024,5,6,7,8")
            << ProtocolError::OutOfRange;
        QTest::newRow("negative light")
            << Command::ReadLight << QByteArray("o,1,2,3,4,5,-6,7,8") << ProtocolError::OutOfRange;
        QTest::newRow("counter overflow")
            << Command::ReadPositionCounters << QByteArray("h,2147483648,0")
            << ProtocolError::OutOfRange;
        QTest::newRow("A/D above 1023")
            << Command::ReadAnalog << QByteArray("i,4000") << ProtocolError::OutOfRange;
        QTest::newRow("version missing")
            << Command::ReadVersion << QByteArray("b,5.02") << ProtocolError::WrongCount;
    }
    void rejectsBadReplies() {
        QFETCH(Command, command);
        QFETCH(QByteArray, line);
        QFETCH(ProtocolError, error);
        const Reply r = parseReply(command, line);
        QCOMPARE(static_cast<int>(r.error), static_cast<int>(error));
        QVERIFY(!r.detail.isEmpty());
        QVERIFY2(r.detail.contains(QLatin1Char(commandLetter(command))), qPrintable(r.detail));
    }

    void robotSideParsesCommandsWithRangeChecks() {
        ParsedCommand c = parseCommand("D,-127,127");
        QVERIFY(c.ok);
        QCOMPARE(c.command, Command::SetSpeed);
        QCOMPARE(c.args[0], -127);
        QVERIFY(!parseCommand("D,128,0").ok);
        QVERIFY(!parseCommand("D,1").ok);
        QVERIFY(!parseCommand("I,6").ok);
        QVERIFY(!parseCommand("Q").ok);
        QVERIFY(!parseCommand("N,1").ok);
        QVERIFY(parseCommand("L,1,2").ok);
        QVERIFY(parseCommand("A,3800,800,100").ok);
    }

    void repliesRoundTrip() {
        const std::int32_t v[8] = {0, 1, 2, 1023, 4, 5, 6, 7};
        const QByteArray bytes = encodeReply(Command::ReadProximity, v, 8);
        QVERIFY(bytes.endsWith("\r\n"));
        const Reply r = parseReply(Command::ReadProximity, QByteArrayView(bytes).chopped(2));
        QVERIFY(r.ok());
        QCOMPARE(r.values[3], 1023);
        QVERIFY(parseReply(Command::ReadVersion,
                           QByteArrayView(encodeVersionReply("5.02", "5.01")).chopped(2))
                    .ok());
    }
};

QTEST_GUILESS_MAIN(TestProtocol)
#include "tst_protocol.moc"
