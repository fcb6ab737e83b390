#include "util/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QSaveFile>

#include "util/InputError.h"

namespace arbib {

void writeFileAtomically(const QString& path, const QByteArray& data) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        throw InputError(
            path, QCoreApplication::translate("arbib::Files", "cannot open for writing: %1")
                      .arg(file.errorString()));
    }
    if (file.write(data) != data.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        throw InputError(
            path, QCoreApplication::translate("arbib::Files", "write failed: %1").arg(why));
    }
    if (!file.commit()) {
        throw InputError(path,
                         QCoreApplication::translate("arbib::Files", "could not be saved: %1")
                             .arg(file.errorString()));
    }
}

int removeStaleTemporaries(const QString& dir, const QStringList& names) {
    QStringList templates;
    for (const QString& name : names)
        templates << name + QStringLiteral(".??????");
    const QDir d(dir);
    static const QRegularExpression suffix(QStringLiteral("\\.[A-Za-z0-9]{6}$"));
    int removed = 0;
    // The name filters already ask for TARGET plus a dot and six characters; the six must be
    // letters or digits, as QSaveFile's are.
    for (const QString& entry : d.entryList(templates, QDir::Files | QDir::Hidden)) {
        if (!suffix.match(entry).hasMatch())
            continue;
        if (!QFile::remove(d.filePath(entry))) {
            throw InputError(d.filePath(entry),
                             QCoreApplication::translate(
                                 "arbib::Files", "cannot remove this left-over temporary file"));
        }
        ++removed;
    }
    return removed;
}

QByteArray readWholeFile(const QString& path, qint64 maxBytes) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw InputError(path, QCoreApplication::translate("arbib::Files", "cannot open: %1")
                                   .arg(file.errorString()));
    }
    if (file.size() > maxBytes) {
        throw InputError(
            path, QCoreApplication::translate("arbib::Files",
                                              "file is %1 bytes, larger than the %2-byte limit")
                      .arg(file.size())
                      .arg(maxBytes));
    }
    return file.readAll();
}

}  // namespace arbib
