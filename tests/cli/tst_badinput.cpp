// Every malformed file in tests/data/bad-input/ (manifest.tsv) given to the CLI: exit status 2,
// a message that names the file and says what is wrong (the manifest's fragment of the actual
// problem), and no output file touched.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {
const QString kData = QStringLiteral(ARBIB_SOURCE_DIR "/tests/data/bad-input/");

QByteArray millionEntries(const QString& kind) {
    QByteArray out;
    if (kind == QLatin1String("network")) {
        out = "{\"format\":\"arbib-network\",\"version\":1,\"synapses\":[],\"neurons\":[";
        for (int i = 1; i <= 1000000; ++i) {
            if (i > 1)
                out += ',';
            out += "{\"id\":" + QByteArray::number(i) + ",\"kind\":\"inter\"}";
        }
    } else {
        out =
            "{\"format\":\"arbib-world\",\"version\":1,\"width_m\":1,\"height_m\":1,\"objects\":[";
        for (int i = 1; i <= 1000000; ++i) {
            if (i > 1)
                out += ',';
            out +=
                "{\"id\":" + QByteArray::number(i) + ",\"kind\":\"cork\",\"x_m\":0.5,\"y_m\":0.5}";
        }
    }
    return out + "]}";
}
}  // namespace

class TestBadInput : public QObject {
    Q_OBJECT
private slots:
    void rejected_data() {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("fragment");
        QTest::addColumn<bool>("generated");
        QFile manifest(kData + QStringLiteral("manifest.tsv"));
        QVERIFY(manifest.open(QIODevice::ReadOnly | QIODevice::Text));
        int rows = 0;
        while (!manifest.atEnd()) {
            const QString line = QString::fromUtf8(manifest.readLine()).trimmed();
            if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
                continue;
            const QStringList f = line.split(QLatin1Char('\t'));
            // A message naming the file alone would let a file rejected for the wrong reason pass.
            QVERIFY2(!f.value(2).trimmed().isEmpty(),
                     qPrintable(f[1] + QStringLiteral(": no fragment")));
            QTest::newRow(qPrintable(f[1])) << f[0] << f[1] << f.value(2) << (f.size() > 3);
            ++rows;
        }
        QVERIFY(rows >= 60);
    }

    void rejected() {
        QFETCH(QString, kind);
        QFETCH(QString, file);
        QFETCH(QString, fragment);
        QFETCH(bool, generated);
        QTemporaryDir tmp;
        QString input = kData + file;
        if (generated) {
            input = tmp.filePath(QFileInfo(file).fileName());
            QFile f(input);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(millionEntries(kind));
        }
        // An earlier result that must survive the failed command untouched.
        const QString trace = tmp.filePath(QStringLiteral("trace.csv"));
        {
            QFile f(trace);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("earlier result\n");
        }
        const QString evoDir = tmp.filePath(QStringLiteral("evo"));
        QStringList args;
        if (kind == QLatin1String("network")) {
            args << QStringLiteral("run") << QStringLiteral("--network") << input;
        } else if (kind == QLatin1String("world") || kind == QLatin1String("michel")) {
            args << QStringLiteral("run") << QStringLiteral("--network")
                 << QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json")
                 << QStringLiteral("--world") << input;
        } else {
            args << QStringLiteral("evolve") << QStringLiteral("--config") << input
                 << QStringLiteral("--out") << evoDir << QStringLiteral("--quiet");
        }
        if (kind != QLatin1String("config")) {
            args << QStringLiteral("--steps") << QStringLiteral("1") << QStringLiteral("--trace")
                 << trace;
        }
        QProcess p;
        p.start(QStringLiteral(ARBIB_CLI), args);
        QVERIFY(p.waitForFinished(60000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QVERIFY2(p.exitCode() == 2,
                 qPrintable(QStringLiteral("exit %1: %2").arg(p.exitCode()).arg(err)));
        QVERIFY2(err.contains(QFileInfo(input).fileName()), qPrintable(err));
        QVERIFY2(err.contains(fragment, Qt::CaseInsensitive), qPrintable(err));
        QVERIFY2(!err.contains(QStringLiteral("internal error")), qPrintable(err));
        QFile f(trace);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("earlier result\n"));
        QVERIFY(!QFileInfo::exists(evoDir));
    }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "tst_badinput.moc"
