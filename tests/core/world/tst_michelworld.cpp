// Import of Michel Khepera Simulator .world files: the shipped sample gives the expected
// obstacles in our frame (y flipped, mm -> m, bitmap merged into rectangles), and malformed
// files fail with the line number.
#include <QFile>
#include <QtTest>
#include <cmath>

#include "util/InputError.h"
#include "world/BuiltinWorlds.h"
#include "world/MichelWorld.h"
#include "world/RectGeometry.h"

using namespace arbib;

namespace {

const QString kSample = QStringLiteral(ARBIB_SOURCE_DIR "/examples/worlds/sample.world");

QByteArray sampleBytes() {
    QFile f(kSample);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

const WorldObject* findAt(const World& w, ObjectKind kind, double x, double y) {
    for (const WorldObject& o : w.objects) {
        if (o.kind == kind && std::abs(o.x - x) < 1e-9 && std::abs(o.y - y) < 1e-9)
            return &o;
    }
    return nullptr;
}

/// A minimal file: header, names, `words` bitmap words (all zero unless patched), objects.
QByteArray makeFile(int words, const QByteArray& objects, const QByteArray& header = "1,0") {
    QByteArray out = header + "\nbrick\n0\ncork\n0\nlamp\n0\n";
    for (int i = 0; i < words; ++i) out += (i % 500 == 499) ? "0,\n" : "0,";
    return out + objects;
}

}  // namespace

class TestMichelWorld : public QObject {
    Q_OBJECT
private slots:
    void importsSample();
    void objectLineGluedToBitmap();
    void bitOrderAndMerging();
    void loadWorldByExtension();
    void malformed_data();
    void malformed();
};

void TestMichelWorld::importsSample() {
    const World w = importMichelWorldFile(kSample);
    QCOMPARE(w.name, QStringLiteral("sample"));
    QVERIFY(w.validate().empty());
    QCOMPARE(w.objects.size(), std::size_t{6});
    int rects = 0;
    for (const WorldObject& o : w.objects) rects += o.kind == ObjectKind::Rect;
    QCOMPARE(rects, 2);

    // Rows 100-104, columns 100-299 (2 mm pixels, row 0 at the top).
    const WorldObject* bar = findAt(w, ObjectKind::Rect, 0.4, 0.795);
    QVERIFY(bar);
    QVERIFY(std::abs(bar->length - 0.4) < 1e-12 && std::abs(bar->width - 0.01) < 1e-12);
    // Rows 200-399, columns 400-404.
    const WorldObject* post = findAt(w, ObjectKind::Rect, 0.805, 0.4);
    QVERIFY(post);
    QVERIFY(std::abs(post->length - 0.01) < 1e-12 && std::abs(post->width - 0.4) < 1e-12);

    // Objects: Michel mm with y down -> metres with y up; angles negated.
    const WorldObject* b1 = findAt(w, ObjectKind::Brick, 0.2, 0.7);
    QVERIFY(b1);
    QCOMPARE(b1->angle, 0.0);
    QCOMPARE(b1->length, 0.05);
    const WorldObject* b2 = findAt(w, ObjectKind::Brick, 0.5, 0.5);
    QVERIFY(b2);
    QVERIFY(std::abs(b2->angle + M_PI / 2) < 1e-12);
    const WorldObject* lamp = findAt(w, ObjectKind::Lamp, 0.3, 0.15);
    QVERIFY(lamp && lamp->lampOn);
    QCOMPARE(lamp->length, 0.034);
    const WorldObject* cork = findAt(w, ObjectKind::Cork, 0.7, 0.1);
    QVERIFY(cork);
    QVERIFY(std::abs(cork->angle + M_PI / 4) < 1e-12);

    // The start pose is free.
    for (const WorldObject& o : w.objects) {
        QVERIFY(OrientedRect(o).distanceTo(w.robotStart.x, w.robotStart.y) >= 0.04 - 1e-12);
    }
}

void TestMichelWorld::objectLineGluedToBitmap() {
    // Michel's writer puts the first object line right after the last "%lx," word.
    QByteArray data = sampleBytes();
    QVERIFY(!data.isEmpty());
    const qsizetype at = data.indexOf(",\n0,200,300");
    QVERIFY(at > 0);
    data.remove(at + 1, 1);
    data.replace('\n', "\r\n");
    const World w = importMichelWorld(data, QStringLiteral("glued.world"));
    QCOMPARE(w.objects.size(), std::size_t{6});
}

void TestMichelWorld::bitOrderAndMerging() {
    // Word column 0 (pixels 0-31) row 10 = 0x3 -> pixels 0 and 1; word column 1 row 10 = 0x1
    // -> pixel 32. Rows 10 and 11 identical -> merged.
    QByteArray data = makeFile(0, "");
    for (int col = 0; col < 16; ++col) {
        for (int row = 0; row < 500; ++row) {
            QByteArray word = "0";
            if (col == 0 && (row == 10 || row == 11))
                word = "3";
            if (col == 1 && row == 10)
                word = "1";
            if (col == 15 && row == 0)
                word = "80000000";  // pixel 511: outside the world
            data += word + ",";
        }
        data += "\n";
    }
    data.replace("1,0\n", "0,0\n");
    const World w = importMichelWorld(data, QStringLiteral("bits.world"));
    QCOMPARE(w.objects.size(), std::size_t{2});
    const WorldObject* pair = findAt(w, ObjectKind::Rect, 0.002, 1.0 - 0.022);
    QVERIFY(pair);
    QVERIFY(std::abs(pair->length - 0.004) < 1e-12 && std::abs(pair->width - 0.004) < 1e-12);
    const WorldObject* single = findAt(w, ObjectKind::Rect, 0.065, 1.0 - 0.021);
    QVERIFY(single);
}

void TestMichelWorld::loadWorldByExtension() {
    const World w = loadWorld(kSample);
    QCOMPARE(w.objects.size(), std::size_t{6});
}

void TestMichelWorld::malformed_data() {
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("line 1: unexpected end of file");
    QTest::newRow("bad header") << QByteArray("hello\n")
                                << QStringLiteral("line 1: expected the header");
    QTest::newRow("unknown type name")
        << QByteArray("1,0\nbrick\n0\ntree\n0\n")
        << QStringLiteral("line 4: unknown object type name \"tree\"");
    QTest::newRow("short bitmap") << makeFile(7999, "")
                                  << QStringLiteral(
                                         "unexpected end of file, expected a bitmap word");
    QTest::newRow("bad hex") << makeFile(10, "zz,")
                             << QStringLiteral("line 8: bitmap word 11 of 8000");
    QTest::newRow("word too wide") << makeFile(1, "123456789,") << QStringLiteral("bitmap word 2");
    QTest::newRow("missing objects")
        << makeFile(8000, "") << QStringLiteral("expected an object line");
    QTest::newRow("chain cut short")
        << makeFile(8000, "0,500,500,0,1\n") << QStringLiteral("expected an object line");
    QTest::newRow("short object line")
        << makeFile(8000, "0,500,500\n") << QStringLiteral("line 24: expected an object line");
    QTest::newRow("bad type") << makeFile(8000, "7,500,500,0,0\n")
                              << QStringLiteral("object type 7");
    QTest::newRow("bad number") << makeFile(8000, "0,abc,500,0,0\n") << QStringLiteral("x (mm)");
    QTest::newRow("outside") << makeFile(8000, "0,995,500,0,0\n")
                             << QStringLiteral("extends outside the 1000 x 1000 mm world");
    QTest::newRow("trailing") << makeFile(8000, "0,500,500,0,0\n0,100,100,0,0\n")
                              << QStringLiteral(
                                     "line 25: unexpected content after the last object");
    QTest::newRow("content but obj=0") << makeFile(8000, "0,500,500,0,0\n", "0,0")
                                       << QStringLiteral("unexpected content after the bitmap");
}

void TestMichelWorld::malformed() {
    QFETCH(QByteArray, data);
    QFETCH(QString, expected);
    try {
        importMichelWorld(data, QStringLiteral("bad.world"));
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QVERIFY2(e.message().startsWith(QStringLiteral("bad.world: ")), qPrintable(e.message()));
        QVERIFY2(e.message().contains(expected), qPrintable(e.message()));
    }
}

QTEST_GUILESS_MAIN(TestMichelWorld)
#include "tst_michelworld.moc"
