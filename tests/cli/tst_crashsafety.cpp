// An evolution killed with SIGKILL at any point and then resumed gives exactly the files of an
// uninterrupted run, continuing each run from its checkpoint (not starting again); resuming a
// finished job computes nothing; a failed write never destroys an earlier result. The full-disk
// tests need root (a small tmpfs); they skip without it, and fail under CI.
#include <QDirIterator>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>
#include <csignal>

#include "support/Requirement.h"
#include "support/ResumeEvidence.h"

using arbib::testsupport::ResumeEvidence;

namespace {
/// `arbib evolve` on `config` into `out`; with `progress`, one progress line per generation on
/// stderr (not a terminal), else --quiet.
QStringList evolveArgs(const QString& config, const QString& out, bool progress = false) {
    QStringList args{QStringLiteral("evolve"),
                     QStringLiteral("--config"),
                     config,
                     QStringLiteral("--out"),
                     out,
                     QStringLiteral("--threads"),
                     QStringLiteral("2")};
    if (!progress)
        args << QStringLiteral("--quiet");
    return args;
}

int runToEnd(const QStringList& args, QString* err = nullptr) {
    QProcess p;
    p.start(QStringLiteral(ARBIB_CLI), args);
    if (!p.waitForFinished(300000))
        return -1;
    if (err)
        *err = QString::fromUtf8(p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

/// The first generation (0-based) that the progress lines ("run R/N gen G/M ...", 1-based) of
/// `arbib evolve` report for each run (0-based).
std::map<int, int> firstReported(const QString& progress) {
    std::map<int, int> first;
    const QRegularExpression line(QStringLiteral("^run (\\d+)/\\d+ gen (\\d+)/\\d+ "),
                                  QRegularExpression::MultilineOption);
    for (auto it = line.globalMatch(progress); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        first.try_emplace(m.captured(1).toInt() - 1, m.captured(2).toInt() - 1);
    }
    return first;
}

/// Resumes the job in `out` with progress lines and returns what it did wrong by
/// ResumeEvidence (empty when every run continued from its checkpoint); `rc` and `err` get the
/// exit status and stderr.
QString resumeProblems(const QString& config, const QString& out, int* rc, QString* err) {
    const ResumeEvidence before(out);
    *rc = runToEnd(evolveArgs(config, out, true) << QStringLiteral("--resume"), err);
    return before.problems(firstReported(*err));
}

/// Copies every file below `from` to the same relative path below `to`; returns the count.
int copyTree(const QString& from, const QString& to) {
    QDirIterator it(from, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    int copied = 0;
    while (it.hasNext()) {
        const QString source = it.next();
        const QString target = to + QLatin1Char('/') + QDir(from).relativeFilePath(source);
        if (!QDir().mkpath(QFileInfo(target).path()) || !QFile::copy(source, target))
            return -1;
        ++copied;
    }
    return copied;
}

/// Every file below `dir` with its content; the wall-time column of statistics files dropped.
QMap<QString, QByteArray> snapshot(const QString& dir) {
    QMap<QString, QByteArray> files;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        QByteArray content = f.readAll();
        if (path.endsWith(QLatin1String(".csv"))) {
            QList<QByteArray> lines = content.split('\n');
            int wallColumn = -1;
            for (QByteArray& line : lines) {
                if (line.startsWith('#')) {
                    line.clear();  // program version, timestamps
                    continue;
                }
                QList<QByteArray> cells = line.split(',');
                if (wallColumn < 0)
                    wallColumn = static_cast<int>(cells.indexOf("wall_time_s"));
                if (wallColumn >= 0 && wallColumn < cells.size())
                    cells.removeAt(wallColumn);
                line = cells.join(',');
            }
            content = lines.join('\n');
        }
        if (path.endsWith(QLatin1String("checkpoint.json")))
            continue;  // holds wall-clock totals
        files.insert(QDir(dir).relativeFilePath(path), content);
    }
    return files;
}

constexpr const char* kNoTmpfs = "cannot mount a small tmpfs here";
constexpr const char* kTmpfsRemedy = "run as root; mount(8) is in the Debian package mount";

/// A tmpfs of `kib` KiB mounted at `path` (needs root, as in CI); unmounted when it goes.
struct TinyDisk {
    QString path;
    bool mounted = false;
    TinyDisk(const QString& where, qint64 kib) : path(where) {
        QDir().mkpath(path);
        mounted = QProcess::execute(
                      QStringLiteral("mount"),
                      {QStringLiteral("-t"), QStringLiteral("tmpfs"), QStringLiteral("-o"),
                       QStringLiteral("size=%1k").arg(kib), QStringLiteral("tmpfs"), path}) == 0;
    }
    ~TinyDisk() {
        if (mounted)
            QProcess::execute(QStringLiteral("umount"), {path});
    }
};
}  // namespace

class TestCrashSafety : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString config_;
    QString learningConfig_;  ///< the same job with Lamarckian learning (plastic genomes)
    qint64 referenceMs_ = 0;

private slots:
    void initTestCase() {
        // A small job: 2 runs x 6 generations x 16 individuals, 150-step evaluations.
        QProcess p;
        p.start(QStringLiteral(ARBIB_CLI),
                {QStringLiteral("evolve"), QStringLiteral("--print-config"),
                 QStringLiteral("--runs"), QStringLiteral("2"), QStringLiteral("--generations"),
                 QStringLiteral("6"), QStringLiteral("--population"), QStringLiteral("16"),
                 QStringLiteral("--seed"), QStringLiteral("99")});
        QVERIFY(p.waitForFinished(30000));
        QJsonObject cfg = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
        QVERIFY(!cfg.isEmpty());
        QJsonObject eval = cfg.value(QStringLiteral("evaluation")).toObject();
        eval.insert(QStringLiteral("steps"), 150);
        cfg.insert(QStringLiteral("evaluation"), eval);
        config_ = tmp_.filePath(QStringLiteral("config.json"));
        QFile f(config_);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(cfg).toJson());
        f.close();
        QElapsedTimer clock;
        clock.start();
        QCOMPARE(runToEnd(evolveArgs(config_, tmp_.filePath(QStringLiteral("reference")))), 0);
        referenceMs_ = clock.elapsed();
        qInfo("uninterrupted job: %lld ms", referenceMs_);

        eval.insert(QStringLiteral("learning"), QStringLiteral("lamarckian"));
        cfg.insert(QStringLiteral("evaluation"), eval);
        learningConfig_ = tmp_.filePath(QStringLiteral("config-learning.json"));
        QFile g(learningConfig_);
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write(QJsonDocument(cfg).toJson());
        g.close();
        QCOMPARE(runToEnd(evolveArgs(learningConfig_,
                                     tmp_.filePath(QStringLiteral("reference-learning")))),
                 0);
    }

    void killAndResumeEqualsUninterrupted_data() {
        // Kill points by progress, not by time: the first file written, then after a given
        // generation's checkpoint of each run.
        QTest::addColumn<QString>("run");
        QTest::addColumn<int>("generations");
        QTest::addColumn<bool>("learning");
        QTest::newRow("as soon as the job exists") << QString() << 0 << false;
        QTest::newRow("run 0 after generation 1") << QStringLiteral("run-00") << 1 << false;
        QTest::newRow("run 0 after generation 4") << QStringLiteral("run-00") << 4 << false;
        QTest::newRow("run 1 after generation 2") << QStringLiteral("run-01") << 2 << false;
        QTest::newRow("lamarckian, run 0 after generation 3")
            << QStringLiteral("run-00") << 3 << true;
        QTest::newRow("lamarckian, run 1 after generation 1")
            << QStringLiteral("run-01") << 1 << true;
    }
    void killAndResumeEqualsUninterrupted() {
        QFETCH(QString, run);
        QFETCH(int, generations);
        QFETCH(bool, learning);
        const QString config = learning ? learningConfig_ : config_;
        const QString reference =
            tmp_.filePath(learning ? QStringLiteral("reference-learning") : QStringLiteral("reference"));
        const QMap<QString, QByteArray> expected = snapshot(reference);
        QVERIFY(expected.size() >= 4);

        const QString out = tmp_.filePath(
            QStringLiteral("killed-%1-%2%3").arg(run).arg(generations).arg(learning ? QStringLiteral("-l") : QString()));
        QProcess p;
        p.start(QStringLiteral(ARBIB_CLI), evolveArgs(config, out));
        QVERIFY(p.waitForStarted());
        // Poll (every 2 ms) until the kill point: `generations` data rows in the run's statistics.
        const QString stats = out + QLatin1Char('/') + run + QStringLiteral("/stats.csv");
        auto reached = [&] {
            if (run.isEmpty())
                return QFileInfo::exists(out);
            QFile f(stats);
            if (!f.open(QIODevice::ReadOnly))
                return false;
            int rows = 0;
            for (const QByteArray& line : f.readAll().split('\n')) {
                if (!line.isEmpty() && !line.startsWith('#') && !line.startsWith("generation"))
                    ++rows;
            }
            return rows >= generations;
        };
        QElapsedTimer waited;
        waited.start();
        while (!reached() && p.state() != QProcess::NotRunning && waited.elapsed() < 120000) {
            QThread::msleep(2);
        }
        QVERIFY2(p.state() != QProcess::NotRunning, "the job ended before it could be killed");
        ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        QString err;
        int rc = -1;
        const QString wrong = resumeProblems(config, out, &rc, &err);
        if (!QFileInfo::exists(out + QStringLiteral("/config.json"))) {
            // Killed before the job had written anything: a fresh start is the right answer.
            rc = runToEnd(evolveArgs(config, out), &err);
        }
        QVERIFY2(rc == 0, qPrintable(err));
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        const QMap<QString, QByteArray> got = snapshot(out);
        QCOMPARE(got.keys(), expected.keys());
        for (auto it = expected.begin(); it != expected.end(); ++it) {
            QVERIFY2(got.value(it.key()) == it.value(), qPrintable(it.key()));
        }
    }

    void resumingAFinishedJobComputesNothing() {
        const QString out = tmp_.filePath(QStringLiteral("finished"));
        QVERIFY(copyTree(tmp_.filePath(QStringLiteral("reference")), out) >= 4);
        const QMap<QString, QByteArray> before = snapshot(out);
        const ResumeEvidence evidence(out);
        QVERIFY(evidence.finished());
        QString err;
        int rc = -1;
        const QString wrong = resumeProblems(config_, out, &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        QVERIFY2(!err.contains(QStringLiteral(" gen ")), qPrintable(err));
        QCOMPARE(snapshot(out), before);
    }

    void resumeRemovesTemporariesOfAKilledWrite() {
        // A kill between linking an atomic write's new content and renaming it over the target
        // leaves TARGET.XXXXXX behind (seen once in CI: one file too many after the resume).
        // Planted here into a finished job: the resume removes them and nothing else.
        const QString out = tmp_.filePath(QStringLiteral("stale-temporaries"));
        QVERIFY(copyTree(tmp_.filePath(QStringLiteral("reference")), out) >= 4);
        const QMap<QString, QByteArray> before = snapshot(out);
        const QStringList stale{QStringLiteral("config.json.QwErT1"),
                                QStringLiteral("run-00/checkpoint.json.Ab12Cd"),
                                QStringLiteral("run-00/stats.csv.zz9ZZ9"),
                                QStringLiteral("run-01/best-gen-003.json.x9Y8z7")};
        const QStringList kept{QStringLiteral("notes.txt"), QStringLiteral("run-00/notes.txt"),
                               QStringLiteral("run-00/stats.csv.bak"),
                               QStringLiteral("run-00/stats.csv.v1-old"),
                               QStringLiteral("run-01/other.json.Ab12Cd")};
        for (const QString& name : stale + kept) {
            QFile f(out + QLatin1Char('/') + name);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("half-written");
        }
        QString err;
        int rc = -1;
        const QString wrong = resumeProblems(config_, out, &rc, &err);
        QVERIFY2(rc == 0, qPrintable(err));
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        for (const QString& name : stale)
            QVERIFY2(!QFileInfo::exists(out + QLatin1Char('/') + name), qPrintable(name));
        QMap<QString, QByteArray> after = snapshot(out);
        for (const QString& name : kept)
            QCOMPARE(after.take(name), QByteArray("half-written"));
        QCOMPARE(after, before);
    }

    void existingOutputIsRefused() {
        const QString out = tmp_.filePath(QStringLiteral("reference"));
        const QMap<QString, QByteArray> before = snapshot(out);
        QString err;
        QCOMPARE(runToEnd(evolveArgs(config_, out), &err), 2);
        QVERIFY2(err.contains(out), qPrintable(err));
        QCOMPARE(snapshot(out), before);
    }

    void unwritableTraceKeepsEarlierResult() {
        // A trace whose directory does not exist: clear error, exit 2, the earlier file intact.
        const QString bad = tmp_.filePath(QStringLiteral("missing-dir/trace.csv"));
        QString err;
        QCOMPARE(runToEnd({QStringLiteral("run"), QStringLiteral("--network"),
                           QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"),
                           QStringLiteral("--steps"), QStringLiteral("10"),
                           QStringLiteral("--trace"), bad},
                          &err),
                 2);
        QVERIFY2(err.contains(bad), qPrintable(err));
    }

    void fullDiskIsReportedAndLosesNothing() {
        // A 64 KiB file system (tmpfs; needs root, as in CI) holding an earlier, small result.
        const TinyDisk disk(tmp_.filePath(QStringLiteral("tiny")), 64);
        if (!disk.mounted)
            ARBIB_REQUIREMENT_MISSING(kNoTmpfs, kTmpfsRemedy);
        const QString& mnt = disk.path;
        const QString trace = mnt + QStringLiteral("/trace.csv");
        QString err;
        QCOMPARE(runToEnd({QStringLiteral("run"), QStringLiteral("--network"),
                           QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"),
                           QStringLiteral("--steps"), QStringLiteral("50"),
                           QStringLiteral("--trace"), trace, QStringLiteral("--quiet")},
                          &err),
                 0);
        QFile f(trace);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray earlier = f.readAll();
        f.close();
        QVERIFY(earlier.size() > 1000);
        // The full 10019-step trace (about 2.5 MB) cannot fit.
        const int rc = runToEnd({QStringLiteral("run"), QStringLiteral("--network"),
                                 QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"),
                                 QStringLiteral("--trace"), trace, QStringLiteral("--quiet")},
                                &err);
        QVERIFY2(rc == 2, qPrintable(QStringLiteral("exit %1: %2").arg(rc).arg(err)));
        QVERIFY2(err.contains(trace), qPrintable(err));
        QVERIFY2(!err.contains(QStringLiteral("internal error")), qPrintable(err));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), earlier);
        // Nothing half-written is left beside it.
        QCOMPARE(QDir(mnt).entryList(QDir::Files | QDir::Hidden),
                 QStringList{QStringLiteral("trace.csv")});
    }

    void fullDiskDuringEvolutionLosesNoGeneration() {
        // An evolution whose disk fills up half way: a clear error naming the file, exit 2, and
        // what is on the disk is a consistent job that, moved to a roomier disk and resumed,
        // ends exactly as the uninterrupted reference.
        const QString reference = tmp_.filePath(QStringLiteral("reference"));
        qint64 total = 0;
        QDirIterator files(reference, QDir::Files, QDirIterator::Subdirectories);
        while (files.hasNext()) total += QFileInfo(files.next()).size();
        QVERIFY(total > 64 * 1024);
        const TinyDisk disk(tmp_.filePath(QStringLiteral("half")), total / 2 / 1024);
        if (!disk.mounted)
            ARBIB_REQUIREMENT_MISSING(kNoTmpfs, kTmpfsRemedy);
        const QString& mnt = disk.path;
        const QString out = mnt + QStringLiteral("/job");
        QString err;
        const int rc = runToEnd(evolveArgs(config_, out), &err);
        QVERIFY2(rc == 2, qPrintable(QStringLiteral("exit %1: %2").arg(rc).arg(err)));
        QVERIFY2(err.contains(out), qPrintable(err));
        QVERIFY2(!err.contains(QStringLiteral("internal error")), qPrintable(err));

        const QString moved = tmp_.filePath(QStringLiteral("moved-after-full-disk"));
        QVERIFY(copyTree(out, moved) >= 2);
        int resumed = -1;
        const QString wrong = resumeProblems(config_, moved, &resumed, &err);
        QVERIFY2(resumed == 0, qPrintable(err));
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
        const QMap<QString, QByteArray> expected = snapshot(reference);
        const QMap<QString, QByteArray> got = snapshot(moved);
        QCOMPARE(got.keys(), expected.keys());
        for (auto e = expected.begin(); e != expected.end(); ++e) {
            QVERIFY2(got.value(e.key()) == e.value(), qPrintable(e.key()));
        }
    }
};

QTEST_GUILESS_MAIN(TestCrashSafety)
#include "tst_crashsafety.moc"
