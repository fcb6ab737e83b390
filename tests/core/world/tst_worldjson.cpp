// World JSON: exact round trips of the built-in worlds and of the shipped example files (written
// back byte for byte), the "solid" flag of markers, and a clear InputError (file name + JSON
// key) for each kind of malformed input.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "util/InputError.h"
#include "world/BuiltinWorlds.h"
#include "world/RectGeometry.h"
#include "world/WorldJson.h"

using namespace arbib;

namespace {

QByteArray withObject(const QByteArray& objectJson) {
    return QByteArray(R"({"format": "arbib-world", "version": 1, "name": "t", "width_m": 1,
        "height_m": 1, "objects": [)") +
           objectJson + "]}";
}

const QByteArray kGoodObject =
    R"({"id": 1, "kind": "brick", "x_m": 0.5, "y_m": 0.5, "angle_deg": 90})";

}  // namespace

class TestWorldJson : public QObject {
    Q_OBJECT
private slots:
    void builtinsAreValid_data();
    void builtinsAreValid();
    void roundTrip_data();
    void roundTrip();
    void exampleFilesMatchBuiltins_data();
    void exampleFilesMatchBuiltins();
    void exampleFilesWrittenUnchanged_data();
    void exampleFilesWrittenUnchanged();
    void nonSolidObjects_data();
    void nonSolidObjects();
    void writeAndReadFile();
    void defaultsAndDegrees();
    void loadWorldDispatch();
    void malformed_data();
    void malformed();
    void tooManyObjects();
};

void TestWorldJson::builtinsAreValid_data() {
    QTest::addColumn<QString>("name");
    for (const QString& n : builtinWorldNames()) QTest::newRow(qPrintable(n)) << n;
}

void TestWorldJson::builtinsAreValid() {
    QFETCH(QString, name);
    const World w = builtinWorld(name);
    QVERIFY2(w.validate().empty(),
             qPrintable(w.validate().empty() ? QString() : w.validate().front()));
    int walls = 0, bricks = 0, lamps = 0;
    for (const WorldObject& o : w.objects) {
        walls += o.kind == ObjectKind::Wall;
        bricks += o.kind == ObjectKind::Brick;
        lamps += o.kind == ObjectKind::Lamp && o.lampOn;
    }
    QCOMPARE(walls, 4);
    QCOMPARE(bricks, 6);
    QCOMPARE(lamps, name == QLatin1String("lamps") ? 4 : 0);
    // The start pose (lower right, facing up) is clear of every obstacle by more than the body.
    QVERIFY(w.robotStart.x > 0.5 && w.robotStart.y < 0.5);
    QCOMPARE(w.robotStart.theta, 1.5707963267948966);
    for (const WorldObject& o : w.objects) {
        QVERIFY(OrientedRect(o).distanceTo(w.robotStart.x, w.robotStart.y) > 0.0275 + 0.03);
    }
    // A corridor of 0.1 m along every wall's inner face is free of bricks and lamps, so a
    // wall-following robot can travel all the way round.
    for (const WorldObject& o : w.objects) {
        if (o.kind == ObjectKind::Wall)
            continue;
        const Aabb b = OrientedRect(o).bounds();
        QVERIFY(b.minX > 0.11 && b.minY > 0.11 && b.maxX < 0.89 && b.maxY < 0.89);
    }
}

void TestWorldJson::roundTrip_data() {
    builtinsAreValid_data();
}

void TestWorldJson::roundTrip() {
    QFETCH(QString, name);
    World w = builtinWorld(name);
    w.objects[5].angle = 0.1234567890123456789;  // an angle with all 17 digits
    w.objects[5].x = 0.6012345678901234;
    const QByteArray json = worldToJson(w);
    QVERIFY(json.contains("\"format\": \"arbib-world\""));
    const World back = parseWorld(json, QStringLiteral("mem.json"));
    QVERIFY(back == w);
    QCOMPARE(worldToJson(back), json);
}

void TestWorldJson::exampleFilesMatchBuiltins_data() {
    builtinsAreValid_data();
}

void TestWorldJson::exampleFilesMatchBuiltins() {
    QFETCH(QString, name);
    const World file =
        readWorldFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/worlds/%1.json").arg(name));
    QVERIFY(file == builtinWorld(name));
}

void TestWorldJson::exampleFilesWrittenUnchanged_data() {
    builtinsAreValid_data();
}

void TestWorldJson::exampleFilesWrittenUnchanged() {
    // Files of solid objects carry no "solid" key, so reading and writing one changes nothing.
    QFETCH(QString, name);
    QFile f(QStringLiteral(ARBIB_SOURCE_DIR "/examples/worlds/%1.json").arg(name));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QCOMPARE(worldToJson(parseWorld(bytes, f.fileName())), bytes);
}

void TestWorldJson::nonSolidObjects_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<bool>("solid");
    QTest::newRow("solid brick") << "brick" << true;
    QTest::newRow("marker brick") << "brick" << false;
    QTest::newRow("marker lamp") << "lamp" << false;
    QTest::newRow("marker cork") << "cork" << false;
    QTest::newRow("marker rect") << "rect" << false;
}

void TestWorldJson::nonSolidObjects() {
    QFETCH(QString, kind);
    QFETCH(bool, solid);
    World w;
    w.name = QStringLiteral("markers");
    WorldObject o;
    objectKindFromString(kind, o.kind);
    o.x = 0.3;
    o.y = 0.7;
    o.lampOn = false;
    o.solid = solid;
    w.add(o);
    const QByteArray json = worldToJson(w);
    QCOMPARE(json.contains("\"solid\": false"), !solid);
    QVERIFY(!json.contains("\"solid\": true"));
    const World back = parseWorld(json, QStringLiteral("mem.json"));
    QCOMPARE(back.objects.at(0).solid, solid);
    QVERIFY(back == w);
    QCOMPARE(worldToJson(back), json);
    // The flag takes part in equality.
    World other = w;
    other.objects[0].solid = !solid;
    QVERIFY(other != w);
    // Given explicitly as true, it reads as the default.
    const World explicitSolid = parseWorld(
        withObject(R"({"id": 1, "kind": "brick", "x_m": 0.5, "y_m": 0.5, "solid": true})"),
        QStringLiteral("t.json"));
    QVERIFY(explicitSolid.objects.at(0).solid);
}

void TestWorldJson::writeAndReadFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("w.json"));
    const World w = builtinWorld(QStringLiteral("lamps"));
    writeWorldFile(path, w);
    QVERIFY(readWorldFile(path) == w);
    QVERIFY(loadWorld(path) == w);
}

void TestWorldJson::defaultsAndDegrees() {
    const World w = parseWorld(withObject(kGoodObject), QStringLiteral("t.json"));
    QCOMPARE(w.objects.size(), std::size_t{1});
    QVERIFY(std::abs(w.objects[0].angle - 1.5707963267948966) < 1e-15);
    QCOMPARE(w.objects[0].length, defaultSize(ObjectKind::Brick).length);
    QCOMPARE(w.objects[0].width, defaultSize(ObjectKind::Brick).width);
    QVERIFY(w.objects[0].solid);
    QVERIFY(w.solidBorder);
}

void TestWorldJson::loadWorldDispatch() {
    QVERIFY(loadWorld(QStringLiteral("arena")) == builtinWorld(QStringLiteral("arena")));
    try {
        loadWorld(QStringLiteral("/nonexistent/dir/x.json"));
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QVERIFY(e.message().contains(QStringLiteral("/nonexistent/dir/x.json")));
    }
    try {
        loadWorld(QStringLiteral("nosuchworld"));
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QVERIFY(e.message().contains(QStringLiteral("nosuchworld")));
        QVERIFY(e.message().contains(QStringLiteral("arena")));
    }
}

void TestWorldJson::malformed_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");  // must appear in the message, after "bad.json: "
    QTest::newRow("not json") << QByteArray("{\"format\": ")
                              << QStringLiteral("invalid JSON at line 1");
    QTest::newRow("nan literal") << withObject(
                                        R"({"id": 1, "kind": "brick", "x_m": NaN, "y_m": 0.5})")
                                 << QStringLiteral("invalid JSON");
    QTest::newRow("overflowing number")
        << withObject(R"({"id": 1, "kind": "brick", "x_m": 1e999, "y_m": 0.5})")
        << QStringLiteral("invalid JSON at line 2");
    QTest::newRow("wrong format") << QByteArray(R"({"format": "arbib-network", "version": 1})")
                                  << QStringLiteral("format");
    QTest::newRow("newer version")
        << QByteArray(
               R"({"format": "arbib-world", "version": 2, "width_m": 1, "height_m": 1, "objects": []})")
        << QStringLiteral("version");
    QTest::newRow("missing width")
        << QByteArray(R"({"format": "arbib-world", "version": 1, "height_m": 1, "objects": []})")
        << QStringLiteral("width_m");
    QTest::newRow("negative height")
        << QByteArray(
               R"({"format": "arbib-world", "version": 1, "width_m": 1, "height_m": -1, "objects": []})")
        << QStringLiteral("height_m");
    QTest::newRow("unknown top key")
        << QByteArray(
               R"({"format": "arbib-world", "version": 1, "width_m": 1, "height_m": 1, "objects": [], "colour": 1})")
        << QStringLiteral("colour: unknown key");
    QTest::newRow("unknown kind") << withObject(
                                         R"({"id": 1, "kind": "tree", "x_m": 0.5, "y_m": 0.5})")
                                  << QStringLiteral("objects[0].kind: unknown kind \"tree\"");
    QTest::newRow("kind not string")
        << withObject(R"({"id": 1, "kind": 3, "x_m": 0.5, "y_m": 0.5})")
        << QStringLiteral("objects[0].kind");
    QTest::newRow("negative length")
        << withObject(R"({"id": 1, "kind": "rect", "x_m": 0.5, "y_m": 0.5, "length_m": -0.1})")
        << QStringLiteral("objects[0].length_m");
    QTest::newRow("zero width")
        << withObject(R"({"id": 1, "kind": "rect", "x_m": 0.5, "y_m": 0.5, "width_m": 0})")
        << QStringLiteral("objects[0].width_m: must be positive");
    QTest::newRow("huge x") << withObject(R"({"id": 1, "kind": "brick", "x_m": 1e300, "y_m": 0.5})")
                            << QStringLiteral("objects[0].x_m");
    QTest::newRow("outside arena")
        << withObject(R"({"id": 1, "kind": "brick", "x_m": 0.99, "y_m": 0.5})")
        << QStringLiteral("objects[0]: the object extends outside");
    QTest::newRow("duplicate id") << withObject(QByteArray(kGoodObject) + "," + kGoodObject)
                                  << QStringLiteral("objects[1].id: duplicate id 1");
    QTest::newRow("zero id") << withObject(R"({"id": 0, "kind": "brick", "x_m": 0.5, "y_m": 0.5})")
                             << QStringLiteral("objects[0].id");
    QTest::newRow("fractional id")
        << withObject(R"({"id": 1.5, "kind": "brick", "x_m": 0.5, "y_m": 0.5})")
        << QStringLiteral("objects[0].id");
    QTest::newRow("both angles")
        << withObject(
               R"({"id": 1, "kind": "brick", "x_m": 0.5, "y_m": 0.5, "angle_deg": 1, "angle_rad": 1})")
        << QStringLiteral("objects[0].angle_deg");
    QTest::newRow("misspelt key")
        << withObject(R"({"id": 1, "kind": "brick", "x_m": 0.5, "y_m": 0.5, "angle": 1})")
        << QStringLiteral("objects[0].angle: unknown key");
    QTest::newRow("lamp_on on brick")
        << withObject(R"({"id": 1, "kind": "brick", "x_m": 0.5, "y_m": 0.5, "lamp_on": false})")
        << QStringLiteral("objects[0].lamp_on");
    QTest::newRow("solid not bool")
        << withObject(R"({"id": 1, "kind": "lamp", "x_m": 0.5, "y_m": 0.5, "solid": "no"})")
        << QStringLiteral("objects[0].solid");
    QTest::newRow("object not object")
        << withObject("42") << QStringLiteral("objects[0]: expected an object");
    QTest::newRow("start outside")
        << QByteArray(
               R"({"format": "arbib-world", "version": 1, "width_m": 1, "height_m": 1, "objects": [],
            "robot_start": {"x_m": 1.5, "y_m": 0.5}})")
        << QStringLiteral("robot_start.x_m");
}

void TestWorldJson::malformed() {
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    try {
        parseWorld(json, QStringLiteral("bad.json"));
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QCOMPARE(e.source(), QStringLiteral("bad.json"));
        QVERIFY2(e.message().startsWith(QStringLiteral("bad.json: ")), qPrintable(e.message()));
        QVERIFY2(e.message().contains(expected), qPrintable(e.message()));
    }
}

void TestWorldJson::tooManyObjects() {
    QByteArray objs;
    for (int i = 1; i <= kMaxWorldObjects + 1; ++i) {
        if (i > 1)
            objs += ',';
        objs += "{}";
    }
    try {
        parseWorld(withObject(objs), QStringLiteral("big.json"));
        QFAIL("expected InputError");
    } catch (const InputError& e) {
        QVERIFY2(e.message().contains(QStringLiteral("objects")) &&
                     e.message().contains(QStringLiteral("100000")),
                 qPrintable(e.message()));
    }
}

QTEST_GUILESS_MAIN(TestWorldJson)
#include "tst_worldjson.moc"
