// Import of Michel Khepera Simulator .world files as KSim reads them: the bitmap is the
// obstacles (its set pixels become rectangles that cover exactly those pixels, y flipped, mm ->
// m), the object list only markers and lamps (type 1 lit, type 3 dark). The robot collides with
// and senses the bitmap, not the objects; a lamp shines but is an obstacle only through its
// scanned pixels. Malformed files fail with the file and the line.
#include <QFile>
#include <QtTest>
#include <cmath>
#include <random>
#include <vector>

#include "robot/Khepera.h"
#include "robot/ObstacleRaster.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"
#include "world/MichelWorld.h"
#include "world/RectGeometry.h"

using namespace arbib;

namespace {

const QString kSample = QStringLiteral(ARBIB_SOURCE_DIR "/examples/worlds/sample.world");
constexpr double kPx = 0.002;  // m per bitmap pixel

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

int countSolid(const World& w, bool solid) {
    int n = 0;
    for (const WorldObject& o : w.objects) n += o.solid == solid;
    return n;
}

/// A minimal file: header, names, `words` bitmap words (all zero), then `objects` verbatim.
QByteArray makeFile(int words, const QByteArray& objects, const QByteArray& header = "1,0") {
    QByteArray out = header + "\nbrick\n0\nlamp\n0\ncork\n0\n";
    for (int i = 0; i < words; ++i) out += (i % 500 == 499) ? "0,\n" : "0,";
    return out + objects;
}

/// A .world file as KSim writes it: the names, the 8000 bitmap words on one line, the first
/// object line glued to the last word's comma.
class KsimFile {
public:
    void set(int row, int col) {
        words_[static_cast<std::size_t>((col / 32) * 500 + row)] |= 1u << (col % 32);
    }
    bool bit(int row, int col) const {
        return (words_[static_cast<std::size_t>((col / 32) * 500 + row)] >> (col % 32)) & 1u;
    }
    /// Rows [r0, r1) x columns [c0, c1).
    void fill(int r0, int r1, int c0, int c1) {
        for (int r = r0; r < r1; ++r)
            for (int c = c0; c < c1; ++c) set(r, c);
    }
    /// The cross KSim draws for a lamp at pixel (x, y), as its "scan" puts it in the bitmap:
    /// a 3 x 3 centre, arms from 4 to 8 pixels out and diagonals from 4 to 6.
    void lampCross(int x, int y) {
        fill(y - 1, y + 2, x - 1, x + 2);
        for (int k = 4; k <= 8; ++k) {
            set(y, x + k);
            set(y, x - k);
            set(y + k, x);
            set(y - k, x);
        }
        for (int k = 4; k <= 6; ++k) {
            set(y + k, x + k);
            set(y - k, x - k);
            set(y - k, x + k);
            set(y + k, x - k);
        }
    }
    void addObject(int type, int xMm, int yMm, int alphaDeg) {
        objects_.push_back(QStringLiteral("%1,%2,%3,%4").arg(type).arg(xMm).arg(yMm).arg(alphaDeg));
    }
    /// As a 32-bit build of KSim writes it, or a 64-bit one (bit 31 copied to bits 32..63).
    QByteArray bytes(bool sixtyFourBit = false) const {
        QByteArray out = objects_.isEmpty() ? "0,0\n" : "1,0\n";
        out += "brick\n0\nlamp\n0\ncork\n0\n";
        for (quint32 w : words_) {
            const qulonglong wide = sixtyFourBit && (w >> 31) ? w | 0xffffffff00000000ull : w;
            out += QByteArray::number(wide, 16) + ',';
        }
        for (int i = 0; i < objects_.size(); ++i)
            out += objects_[i].toLatin1() + (i + 1 < objects_.size() ? ",1\n" : ",0\n");
        return out;
    }

private:
    std::vector<quint32> words_ = std::vector<quint32>(8000, 0u);
    QStringList objects_;
};

/// A world whose bitmap and object list disagree: a wall in the bitmap only (x 700-710 mm,
/// y 200-800 mm in our frame), a brick, a lit lamp and a dark lamp in the object list only.
World mismatchWorld() {
    KsimFile f;
    f.fill(100, 400, 350, 355);
    f.addObject(1, 500, 200, 0);   // lamp on -> (0.5, 0.8)
    f.addObject(3, 500, 800, 0);   // lamp off -> (0.5, 0.2)
    f.addObject(0, 300, 500, 90);  // brick -> (0.3, 0.5), long side along y
    return importMichelWorld(f.bytes(), QStringLiteral("mismatch.world"));
}

KheperaParams quiet() {
    KheperaParams p;
    p.sensorNoise = false;
    p.motorNoise = false;
    // Frictionless push-out, so that a robot pressing into a wall ends touching it exactly:
    // these tests are about what is solid, not about the contact model.
    p.contact = ContactModel::Slide;
    return p;
}

}  // namespace

class TestMichelWorld : public QObject {
    Q_OBJECT
private slots:
    void importsSample();
    void objectLineGluedToBitmap();
    void bitOrderAndMerging();
    void sixtyFourBitWords_data();
    void sixtyFourBitWords();
    void rectanglesCoverExactlyTheSetPixels_data();
    void rectanglesCoverExactlyTheSetPixels();
    void objectTypes_data();
    void objectTypes();
    void markerOverhangingTheEdgeShrinks();
    void robotCollidesWithBitmapNotObjects_data();
    void robotCollidesWithBitmapNotObjects();
    void robotSensesBitmapNotObjects_data();
    void robotSensesBitmapNotObjects();
    void scannedLampShinesAndBlocks();
    void loadWorldByExtension();
    void malformed_data();
    void malformed();
};

void TestMichelWorld::importsSample() {
    const World w = importMichelWorldFile(kSample);
    QCOMPARE(w.name, QStringLiteral("sample"));
    QVERIFY(w.validate().empty());
    // Bitmap: a bar, a post, one scanned brick (1 rectangle) and one scanned lamp cross (17).
    QCOMPARE(countSolid(w, true), 20);
    QCOMPARE(countSolid(w, false), 5);
    for (const WorldObject& o : w.objects) QCOMPARE(o.kind == ObjectKind::Rect, o.solid);

    // Rows 100-104, columns 100-299 (2 mm pixels, row 0 at the top).
    const WorldObject* bar = findAt(w, ObjectKind::Rect, 0.4, 0.795);
    QVERIFY(bar);
    QVERIFY(std::abs(bar->length - 0.4) < 1e-12 && std::abs(bar->width - 0.01) < 1e-12);
    // Rows 200-399, columns 400-404.
    const WorldObject* post = findAt(w, ObjectKind::Rect, 0.805, 0.4);
    QVERIFY(post);
    QVERIFY(std::abs(post->length - 0.01) < 1e-12 && std::abs(post->width - 0.4) < 1e-12);
    // The scanned brick: rows 145-155, columns 87-113.
    const WorldObject* scanned = findAt(w, ObjectKind::Rect, 0.201, 0.699);
    QVERIFY(scanned);
    QVERIFY(std::abs(scanned->length - 0.054) < 1e-12 && std::abs(scanned->width - 0.022) < 1e-12);

    // Objects: Michel mm with y down -> metres with y up; angles negated; all markers.
    const WorldObject* b1 = findAt(w, ObjectKind::Brick, 0.2, 0.7);
    QVERIFY(b1 && !b1->solid);
    QCOMPARE(b1->angle, 0.0);
    QCOMPARE(b1->length, 0.05);
    const WorldObject* b2 = findAt(w, ObjectKind::Brick, 0.5, 0.5);
    QVERIFY(b2 && !b2->solid);
    QVERIFY(std::abs(b2->angle + M_PI / 2) < 1e-12);
    const WorldObject* lampOn = findAt(w, ObjectKind::Lamp, 0.3, 0.15);
    QVERIFY(lampOn && lampOn->lampOn && !lampOn->solid);
    QCOMPARE(lampOn->length, 0.034);
    const WorldObject* lampOff = findAt(w, ObjectKind::Lamp, 0.8, 0.85);
    QVERIFY(lampOff && !lampOff->lampOn && !lampOff->solid);
    const WorldObject* cork = findAt(w, ObjectKind::Cork, 0.7, 0.1);
    QVERIFY(cork && !cork->solid);
    QVERIFY(std::abs(cork->angle + M_PI / 4) < 1e-12);

    // The start pose is 40 mm clear of every obstacle (markers do not count).
    for (const WorldObject& o : w.objects) {
        if (o.solid)
            QVERIFY(OrientedRect(o).distanceTo(w.robotStart.x, w.robotStart.y) >= 0.04 - 1e-12);
    }
}

void TestMichelWorld::objectLineGluedToBitmap() {
    // Michel's writer puts the first object line right after the last "%lx," word.
    QByteArray data = sampleBytes();
    QVERIFY(!data.isEmpty());
    const qsizetype at = data.indexOf(",\n1,300,850");
    QVERIFY(at > 0);
    data.remove(at + 1, 1);
    data.replace('\n', "\r\n");
    const World w = importMichelWorld(data, QStringLiteral("glued.world"));
    QVERIFY(w == importMichelWorld(sampleBytes(), QStringLiteral("glued.world")));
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

void TestMichelWorld::sixtyFourBitWords_data() {
    QTest::addColumn<QByteArray>("word");      // word column 0, row 0
    QTest::addColumn<QVector<int>>("pixels");  // the pixel columns it sets
    QTest::newRow("32-bit, bit 31") << QByteArray("80000001") << QVector<int>{0, 31};
    QTest::newRow("64-bit, bit 31") << QByteArray("ffffffff80000000") << QVector<int>{31};
    QTest::newRow("64-bit, bits 24-31")
        << QByteArray("ffffffffff000000") << QVector<int>{24, 25, 26, 27, 28, 29, 30, 31};
    QTest::newRow("64-bit, all") << QByteArray("ffffffffffffffff") << [] {
        QVector<int> all;
        for (int c = 0; c < 32; ++c) all.push_back(c);
        return all;
    }();
    // Not written by KSim, but read by it as pixel 31: a mask of 1 << 31 sign-extends.
    QTest::newRow("bit 32 only") << QByteArray("100000000") << QVector<int>{31};
    QTest::newRow("bits 0-30") << QByteArray("7fffffff") << [] {
        QVector<int> low;
        for (int c = 0; c < 31; ++c) low.push_back(c);
        return low;
    }();
}

void TestMichelWorld::sixtyFourBitWords() {
    QFETCH(QByteArray, word);
    QFETCH(QVector<int>, pixels);
    QByteArray data = makeFile(0, "", "0,0") + word + ",";
    for (int i = 1; i < 8000; ++i) data += "0,";
    const World w = importMichelWorld(data, QStringLiteral("wide.world"));
    QVector<int> got;
    const ObstacleRaster raster(w);
    for (int c = 0; c < 40; ++c) {
        if (raster.pixel(c, 499))
            got.push_back(c);
    }
    QCOMPARE(got, pixels);
}

void TestMichelWorld::rectanglesCoverExactlyTheSetPixels_data() {
    QTest::addColumn<QString>("pattern");
    QTest::addColumn<int>("expectedRects");  // -1: not known in advance
    QTest::newRow("empty") << "empty" << 0;
    QTest::newRow("full") << "full" << 1;
    QTest::newRow("KSim default border") << "border" << 4;
    QTest::newRow("scanned lamp cross") << "lamp" << 17;
    QTest::newRow("random rectangles") << "blocks" << -1;
    QTest::newRow("random pixels, 5 %") << "sparse" << -1;
    QTest::newRow("random pixels, 50 %") << "dense" << -1;
}

void TestMichelWorld::rectanglesCoverExactlyTheSetPixels() {
    QFETCH(QString, pattern);
    QFETCH(int, expectedRects);
    KsimFile f;
    std::mt19937 gen(1234);
    if (pattern == QLatin1String("full")) {
        f.fill(0, 500, 0, 500);
    } else if (pattern == QLatin1String("border")) {
        // KSim's default world: 13 rows on top, 12 below, 11 columns on each side.
        f.fill(0, 13, 0, 500);
        f.fill(488, 500, 0, 500);
        f.fill(13, 488, 0, 11);
        f.fill(13, 488, 489, 500);
    } else if (pattern == QLatin1String("lamp")) {
        f.lampCross(150, 425);
    } else if (pattern == QLatin1String("blocks")) {
        std::uniform_int_distribution<int> pos(0, 480), size(1, 60);
        for (int i = 0; i < 40; ++i) {
            const int r = pos(gen), c = pos(gen);
            f.fill(r, std::min(500, r + size(gen)), c, std::min(500, c + size(gen)));
        }
    } else if (pattern != QLatin1String("empty")) {
        std::bernoulli_distribution on(pattern == QLatin1String("sparse") ? 0.05 : 0.5);
        for (int r = 0; r < 500; ++r)
            for (int c = 0; c < 500; ++c)
                if (on(gen))
                    f.set(r, c);
    }
    for (int r = 0; r < 500; r += 7) f.set(r, 500 + r % 12);  // beyond the world: ignored
    const World w = importMichelWorld(f.bytes(), QStringLiteral("pixels.world"));
    QVERIFY(w.validate().empty());
    // A 64-bit build of KSim writes the same bitmap with 16-digit words: the same world.
    QVERIFY(importMichelWorld(f.bytes(true), QStringLiteral("pixels.world")) == w);

    // Each set pixel of columns 0..499 is covered by exactly one rectangle, no other pixel is.
    std::vector<int> cover(500 * 500, 0);
    for (const WorldObject& o : w.objects) {
        QVERIFY(o.solid && o.kind == ObjectKind::Rect && o.angle == 0.0);
        const double c0 = (o.x - 0.5 * o.length) / kPx, c1 = (o.x + 0.5 * o.length) / kPx;
        const double r0 = (1.0 - o.y - 0.5 * o.width) / kPx, r1 = (1.0 - o.y + 0.5 * o.width) / kPx;
        for (double e : {c0, c1, r0, r1}) QVERIFY(std::abs(e - std::round(e)) < 1e-6);
        for (int r = static_cast<int>(std::round(r0)); r < static_cast<int>(std::round(r1)); ++r) {
            for (int c = static_cast<int>(std::round(c0)); c < static_cast<int>(std::round(c1));
                 ++c) {
                ++cover[static_cast<std::size_t>(r * 500 + c)];
            }
        }
    }
    int setPixels = 0, runs = 0;
    for (int r = 0; r < 500; ++r) {
        for (int c = 0; c < 500; ++c) {
            const int expected = f.bit(r, c) ? 1 : 0;
            setPixels += expected;
            runs += expected && (c == 0 || !f.bit(r, c - 1));
            if (cover[static_cast<std::size_t>(r * 500 + c)] != expected)
                QFAIL(qPrintable(QStringLiteral("pixel row %1 column %2 covered %3 times")
                                     .arg(r)
                                     .arg(c)
                                     .arg(cover[static_cast<std::size_t>(r * 500 + c)])));
        }
    }
    // The robot's Michel IR raster of the imported world is the file's bitmap, pixel for pixel
    // (raster rows count up from y = 0, bitmap rows down from y = 1 m).
    const ObstacleRaster raster(w);
    QCOMPARE(raster.columns(), 500);
    QCOMPARE(raster.rows(), 500);
    int differ = 0;
    for (int r = 0; r < 500; ++r)
        for (int c = 0; c < 500; ++c) differ += raster.pixel(c, 499 - r) != f.bit(r, c);
    QCOMPARE(differ, 0);

    const int rects = static_cast<int>(w.objects.size());
    QVERIFY(rects <= runs);  // merging rows never adds rectangles
    if (expectedRects >= 0)
        QCOMPARE(rects, expectedRects);
    qInfo("%d set pixels, %d row runs, %d rectangles", setPixels, runs, rects);
}

void TestMichelWorld::objectTypes_data() {
    QTest::addColumn<int>("type");
    QTest::addColumn<QString>("kind");
    QTest::addColumn<bool>("lampOn");
    QTest::addColumn<double>("length");
    QTest::newRow("0 brick") << 0 << "brick" << true << 0.05;
    QTest::newRow("1 lamp on") << 1 << "lamp" << true << 0.034;
    QTest::newRow("2 cork") << 2 << "cork" << true << 0.016;
    QTest::newRow("3 lamp off") << 3 << "lamp" << false << 0.034;
}

void TestMichelWorld::objectTypes() {
    QFETCH(int, type);
    QFETCH(QString, kind);
    QFETCH(bool, lampOn);
    QFETCH(double, length);
    KsimFile f;
    f.addObject(type, 400, 600, 0);
    const World w = importMichelWorld(f.bytes(), QStringLiteral("one.world"));
    QCOMPARE(w.objects.size(), std::size_t{1});
    const WorldObject& o = w.objects[0];
    QCOMPARE(toString(o.kind), kind);
    QVERIFY(!o.solid);
    QCOMPARE(o.x, 0.4);
    QCOMPARE(o.y, 0.4);
    QCOMPARE(o.length, length);
    if (o.kind == ObjectKind::Lamp)
        QCOMPARE(o.lampOn, lampOn);
}

void TestMichelWorld::markerOverhangingTheEdgeShrinks() {
    // KSim lets an object overhang the world's edge (its chaos world has such a brick). The
    // marker keeps its centre and is shrunk to fit; the obstacles (bitmap) are unaffected.
    KsimFile f;
    f.addObject(0, 995, 500, 0);  // brick 50 mm long, centre 5 mm from the right edge
    f.addObject(0, 20, 980, 30);  // rotated brick poking 6.7 mm beyond the left edge
    const World w = importMichelWorld(f.bytes(), QStringLiteral("edge.world"));
    QVERIFY(w.validate().empty());
    QCOMPARE(w.objects.size(), std::size_t{2});
    const WorldObject& a = w.objects[0];
    QCOMPARE(a.x, 0.995);
    QVERIFY(std::abs(a.length - 0.010) < 1e-12 && std::abs(a.width - 0.004) < 1e-12);
    const WorldObject& b = w.objects[1];
    QCOMPARE(b.x, 0.02);
    const Aabb bb = OrientedRect(b).bounds();
    QVERIFY(std::abs(bb.minX) < 1e-12 && bb.minY > 0.0);
    QVERIFY(b.length < 0.04 && std::abs(b.width / b.length - 0.4) < 1e-12);
}

void TestMichelWorld::robotCollidesWithBitmapNotObjects_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("theta");
    QTest::addColumn<double>("travel");  // m, after 4 s at 0.08 m/s (0.32 m when free)
    QTest::newRow("bitmap wall, no object")
        << 0.5 << 0.5 << 0.0 << 0.700 - 0.0275 - 0.5;  // stops at the wall
    QTest::newRow("brick object, no pixels") << 0.15 << 0.5 << 0.0 << 0.32;
    QTest::newRow("lamp on, no pixels") << 0.5 << 0.62 << M_PI / 2 << 0.32;
    QTest::newRow("lamp off, no pixels") << 0.5 << 0.38 << -M_PI / 2 << 0.32;
}

void TestMichelWorld::robotCollidesWithBitmapNotObjects() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, theta);
    QFETCH(double, travel);
    const Pose start{x, y, theta};
    KheperaSim sim(mismatchWorld(), quiet());
    sim.setPose(start);
    QCOMPARE(sim.pose().x, start.x);
    QCOMPARE(sim.pose().y, start.y);
    Rng rng(1);
    int touching = 0;
    for (int i = 0; i < 80; ++i) touching += sim.move({0.08, 0.08}, 0.05, rng) > 0;
    const double moved = std::hypot(sim.pose().x - start.x, sim.pose().y - start.y);
    QVERIFY2(std::abs(moved - travel) < 1e-4, qPrintable(QString::number(moved)));
    QCOMPARE(touching > 0, travel < 0.32);
}

void TestMichelWorld::robotSensesBitmapNotObjects_data() {
    // The robot faces +x with its front sensors (24.5 mm ahead of its centre) 15 mm from the
    // near face of each thing.
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<bool>("seen");    // IR
    QTest::addColumn<bool>("bright");  // light
    QTest::newRow("bitmap wall, no object") << 0.700 - 0.0395 << 0.5 << true << false;
    QTest::newRow("brick object, no pixels") << 0.290 - 0.0395 << 0.5 << false << false;
    QTest::newRow("lamp on, no pixels") << 0.483 - 0.0395 << 0.8 << false << true;
    QTest::newRow("lamp off, no pixels") << 0.483 - 0.0395 << 0.2 << false << false;
}

void TestMichelWorld::robotSensesBitmapNotObjects() {
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(bool, seen);
    QFETCH(bool, bright);
    for (IrModel model : {IrModel::Michel1996, IrModel::KheperaII}) {
        KheperaParams p = quiet();
        p.irModel = model;
        KheperaSim sim(mismatchWorld(), p);
        sim.setPose({x, y, 0.0});
        Rng rng(1);
        const SensorFrame f = sim.sense(rng);
        const double ir = std::max(f.ir[2], f.ir[3]);
        QVERIFY2(seen ? ir > 100.0 : ir == 0.0, qPrintable(QString::number(ir)));
        const double light = std::min(f.light[2], f.light[3]);
        QVERIFY2(bright ? light < 200.0 : light == 500.0, qPrintable(QString::number(light)));
    }
}

void TestMichelWorld::scannedLampShinesAndBlocks() {
    // The sample's lit lamp at (0.3, 0.15) m is scanned: its cross is in the bitmap. Light
    // occlusion (on by default) does not let the cross that draws the lamp shadow it.
    const World w = importMichelWorldFile(kSample);
    KheperaSim sim(w, quiet());
    QVERIFY(sim.params().lightOcclusion);
    sim.setPose({0.3 - 0.1 - 0.0245, 0.15 - 0.0055, 0.0});  // sensor 2 100 mm from the lamp
    Rng rng(1);
    const double light = sim.sense(rng).light[2];
    QVERIFY2(std::abs(light - (500.0 - 0.6 * 450.0)) < 1e-9, qPrintable(QString::number(light)));
    // Driven at the lamp along its left arm (pixel row 425: y 148-150 mm), the robot stops at
    // the arm's tip (x = 284 mm): the cross is an obstacle.
    sim.setPose({0.2, 0.149, 0.0});
    int touching = 0;
    for (int i = 0; i < 40; ++i) touching += sim.move({0.08, 0.08}, 0.05, rng) > 0;
    QVERIFY(touching > 0);
    QVERIFY2(std::abs(sim.pose().x - (0.284 - 0.0275)) < 1e-4,
             qPrintable(QString::number(sim.pose().x)));
}

void TestMichelWorld::loadWorldByExtension() {
    const World w = loadWorld(kSample);
    QCOMPARE(w.objects.size(), std::size_t{25});
}

void TestMichelWorld::malformed_data() {
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("line 1: unexpected end of file");
    QTest::newRow("bad header") << QByteArray("hello\n")
                                << QStringLiteral("line 1: expected the header");
    QTest::newRow("unknown type name")
        << QByteArray("1,0\nbrick\n0\ntree\n0\n")
        << QStringLiteral("line 4: expected the object type name \"lamp\"");
    QTest::newRow("type names in another order")
        << QByteArray("1,0\nbrick\n0\ncork\n0\nlamp\n0\n")
        << QStringLiteral(
               "line 4: expected the object type name \"lamp\" (KSim names its types "
               "brick, lamp, cork, in this order), found \"cork\"");
    QTest::newRow("short bitmap") << makeFile(7999, "")
                                  << QStringLiteral(
                                         "unexpected end of file, expected a bitmap word");
    QTest::newRow("bad hex") << makeFile(10, "zz,")
                             << QStringLiteral("line 8: bitmap word 11 of 8000");
    QTest::newRow("word too wide")
        << makeFile(1, "12345678901234567,")
        << QStringLiteral("bitmap word 2 of 8000: expected up to 16 hex digits");
    QTest::newRow("missing objects")
        << makeFile(8000, "") << QStringLiteral("expected an object line");
    QTest::newRow("chain cut short")
        << makeFile(8000, "0,500,500,0,1\n") << QStringLiteral("expected an object line");
    QTest::newRow("short object line")
        << makeFile(8000, "0,500,500\n") << QStringLiteral("line 24: expected an object line");
    QTest::newRow("bad type") << makeFile(8000, "7,500,500,0,0\n")
                              << QStringLiteral(
                                     "line 24: object type 7 is not 0 (brick), 1 (lamp on), 2 "
                                     "(cork) or 3 (lamp off)");
    QTest::newRow("type 4") << makeFile(8000, "4,500,500,0,0\n") << QStringLiteral("object type 4");
    QTest::newRow("negative type")
        << makeFile(8000, "-1,500,500,0,0\n") << QStringLiteral("object type -1");
    QTest::newRow("bad number") << makeFile(8000, "0,abc,500,0,0\n") << QStringLiteral("x (mm)");
    QTest::newRow("centre on the edge")
        << makeFile(8000, "0,1000,500,0,0\n")
        << QStringLiteral(
               "line 24: brick at (1000, 500) mm is not inside the 1000 x 1000 mm world");
    QTest::newRow("centre outside")
        << makeFile(8000, "3,500,-1,0,0\n")
        << QStringLiteral("lamp at (500, -1) mm is not inside the 1000 x 1000 mm world");
    QTest::newRow("trailing") << makeFile(8000, "0,500,500,0,0\n0,100,100,0,0\n")
                              << QStringLiteral(
                                     "line 25: unexpected content after the last object");
    QTest::newRow("content but obj=0") << makeFile(8000, "0,500,500,0,0\n", "0,0")
                                       << QStringLiteral("unexpected content after the bitmap");
    QByteArray checkerboard = makeFile(0, "", "0,0");
    for (int i = 0; i < 8000; ++i) checkerboard += i % 2 ? "aaaaaaaa," : "55555555,";
    QTest::newRow("too many rectangles")
        << checkerboard
        << QStringLiteral(
               "125000 objects (125000 rectangles of set bitmap pixels, 0 object "
               "lines), more than the limit of 100000");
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
