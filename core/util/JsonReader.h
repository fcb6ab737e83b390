#pragma once
// Strict reading of versioned JSON files (networks, worlds, configurations). Every failure throws
// InputError naming the file and the JSON path of the offending key ("neurons[3].tau_m_ms") and
// saying what was expected. Numbers must be finite and inside the caller's range.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

namespace arbib {

class JsonReader {
public:
    /// `source` names the file in error messages.
    explicit JsonReader(QString source) : source_(std::move(source)) {}

    /// Parses `data` as a JSON object and checks "format" == format and 1 <= "version" <=
    /// maxVersion. Returns the root object; the version read is available from version().
    QJsonObject parseRoot(const QByteArray& data, const QString& format, int maxVersion);
    int version() const { return version_; }

    /// Required members. `path` is the JSON path of `obj`, used in messages ("" for the root).
    QJsonObject object(const QJsonObject& obj, const QString& path, const QString& key) const;
    QJsonArray array(const QJsonObject& obj, const QString& path, const QString& key,
                     int maxSize = 1000000) const;
    double number(const QJsonObject& obj, const QString& path, const QString& key, double min,
                  double max) const;
    int integer(const QJsonObject& obj, const QString& path, const QString& key, int min,
                int max) const;
    QString string(const QJsonObject& obj, const QString& path, const QString& key) const;
    bool boolean(const QJsonObject& obj, const QString& path, const QString& key) const;

    /// Optional members: return `fallback` when the key is absent, and check like the above
    /// when present.
    double number(const QJsonObject& obj, const QString& path, const QString& key, double min,
                  double max, double fallback) const;
    int integer(const QJsonObject& obj, const QString& path, const QString& key, int min, int max,
                int fallback) const;
    QString string(const QJsonObject& obj, const QString& path, const QString& key,
                   const QString& fallback) const;
    bool boolean(const QJsonObject& obj, const QString& path, const QString& key,
                 bool fallback) const;

    /// Element `index` of `arr` as an object.
    QJsonObject element(const QJsonArray& arr, const QString& path, int index) const;

    /// Throws InputError("source: at PATH: problem").
    [[noreturn]] void fail(const QString& path, const QString& problem) const;

    static QString join(const QString& path, const QString& key) {
        return path.isEmpty() ? key : path + QLatin1Char('.') + key;
    }

private:
    QString source_;
    int version_ = 0;
};

/// Writes a JSON document (keys sorted, indented); numbers are written
/// by Qt's locale-independent shortest round-trip formatting.
QByteArray toJsonBytes(const QJsonObject& root);

}  // namespace arbib
