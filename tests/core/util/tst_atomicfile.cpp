// Files the program writes are replaced whole or not at all.
#include <QTemporaryDir>
#include <QtTest>

#include "util/AtomicFile.h"
#include "util/InputError.h"

class TestAtomicFile : public QObject {
    Q_OBJECT
private slots:
    void writesAndReplaces() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.json"));
        arbib::writeFileAtomically(path, "first");
        QCOMPARE(arbib::readWholeFile(path), QByteArray("first"));
        arbib::writeFileAtomically(path, "second");
        QCOMPARE(arbib::readWholeFile(path), QByteArray("second"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);  // no temporary left behind
    }
    void missingDirectoryIsAClearError() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("no/such/dir/a.json"));
        try {
            arbib::writeFileAtomically(path, "x");
            QFAIL("expected InputError");
        } catch (const arbib::InputError& e) {
            QVERIFY(e.message().contains(path));
        }
    }
    void readOfMissingFileNamesIt() {
        try {
            arbib::readWholeFile(QStringLiteral("/nonexistent/file.json"));
            QFAIL("expected InputError");
        } catch (const arbib::InputError& e) {
            QVERIFY(e.message().startsWith(QStringLiteral("/nonexistent/file.json: ")));
        }
    }
    void sizeLimit() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("big"));
        arbib::writeFileAtomically(path, QByteArray(2000, 'x'));
        QVERIFY_THROWS_EXCEPTION(arbib::InputError, arbib::readWholeFile(path, 1000));
    }
};

QTEST_GUILESS_MAIN(TestAtomicFile)
#include "tst_atomicfile.moc"
