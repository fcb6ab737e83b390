#pragma once
// Atomic file writing: the new content goes to a temporary file in the same directory, which is
// flushed and renamed over the target only when complete (QSaveFile). A failure leaves any
// existing file untouched.
#include <QByteArray>
#include <QString>
#include <QStringList>

namespace arbib {

/// Writes `data` to `path` atomically. Throws InputError naming the path on any failure
/// (unwritable directory, full disk, ...).
void writeFileAtomically(const QString& path, const QByteArray& data);

/// Removes from `dir` the temporaries that an atomic write of one of `names` (wildcards as in
/// QDir::entryList) leaves behind when the process is killed between linking the new content and
/// renaming it over the target: QSaveFile names them TARGET.XXXXXX (six letters or digits).
/// Anything else in `dir` is left alone. Returns how many were removed; throws InputError naming
/// the file when one cannot be removed.
int removeStaleTemporaries(const QString& dir, const QStringList& names);

/// Reads a whole file; throws InputError naming the path when it cannot be opened or is larger
/// than `maxBytes`.
QByteArray readWholeFile(const QString& path, qint64 maxBytes = 64ll * 1024 * 1024);

}  // namespace arbib
