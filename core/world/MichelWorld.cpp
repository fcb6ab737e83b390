#include "world/MichelWorld.h"

#include <QFileInfo>
#include <QList>
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "util/AtomicFile.h"
#include "util/InputError.h"
#include "world/RectGeometry.h"

namespace arbib {

namespace {

constexpr int kWordColumns = 16;
constexpr int kRows = 500;
constexpr int kColumns = 500;     // of the 512 bits per row, those inside the 1000 mm world
constexpr double kPixel = 0.002;  // m
constexpr double kPi = 3.14159265358979323846;

/// A cursor over the file that knows its line number.
class Cursor {
public:
    Cursor(const QByteArray& data, QString source) : data_(data), source_(std::move(source)) {}

    [[noreturn]] void fail(const QString& problem) const {
        throw InputError(source_, QStringLiteral("line %1: %2").arg(line_).arg(problem));
    }
    bool atEnd() {
        skipSpace();
        return pos_ >= data_.size();
    }
    int line() const { return line_; }

    /// The rest of the current line (trimmed), consuming the line end. Skips blank lines first.
    QByteArray readLine(const char* what) {
        skipSpace();
        if (pos_ >= data_.size())
            fail(QStringLiteral("unexpected end of file, expected %1").arg(QLatin1String(what)));
        const qsizetype start = pos_;
        while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
        return data_.mid(start, pos_ - start).trimmed();
    }
    /// A token up to (not including) the next ',' or line end, then consumes the ','.
    QByteArray readWord(const char* what) {
        skipSpace();
        if (pos_ >= data_.size())
            fail(QStringLiteral("unexpected end of file, expected %1").arg(QLatin1String(what)));
        const qsizetype start = pos_;
        while (pos_ < data_.size() && data_[pos_] != ',' && data_[pos_] != '\n' &&
               data_[pos_] != '\r') {
            ++pos_;
        }
        const QByteArray word = data_.mid(start, pos_ - start).trimmed();
        if (pos_ >= data_.size() || data_[pos_] != ',') {
            fail(QStringLiteral("expected ',' after %1").arg(QLatin1String(what)));
        }
        ++pos_;
        return word;
    }

private:
    void skipSpace() {
        while (pos_ < data_.size()) {
            const char c = data_[pos_];
            if (c == '\n') {
                ++line_;
            } else if (c != ' ' && c != '\t' && c != '\r') {
                break;
            }
            ++pos_;
        }
    }

    const QByteArray& data_;
    QString source_;
    qsizetype pos_ = 0;
    int line_ = 1;
};

int parseInt(const Cursor& cur, const QByteArray& text, const char* what) {
    bool ok = false;
    const int v = text.toInt(&ok);
    if (!ok) {
        cur.fail(QStringLiteral("expected an integer %1, found \"%2\"")
                     .arg(QLatin1String(what), QString::fromLatin1(text)));
    }
    return v;
}

double parseNumber(const Cursor& cur, const QByteArray& text, const char* what) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        cur.fail(QStringLiteral("expected a number %1, found \"%2\"")
                     .arg(QLatin1String(what), QString::fromLatin1(text)));
    }
    return v;
}

/// Set bits of the bitmap as rectangles: row runs, merged downwards while identical.
void bitmapToRects(const std::vector<quint32>& words, World& w) {
    struct Open {
        int startRow;
    };
    auto bit = [&words](int row, int col) {
        return (words[static_cast<std::size_t>((col / 32) * kRows + row)] >> (col % 32)) & 1u;
    };
    std::map<std::pair<int, int>, Open> open;  // (c0, c1) -> first row
    auto emitRect = [&w](int c0, int c1, int r0, int r1) {
        // columns [c0, c1), rows [r0, r1); row 0 is the top of the world.
        WorldObject o;
        o.kind = ObjectKind::Rect;
        o.length = (c1 - c0) * kPixel;
        o.width = (r1 - r0) * kPixel;
        o.x = 0.5 * (c0 + c1) * kPixel;
        o.y = 1.0 - 0.5 * (r0 + r1) * kPixel;
        w.add(o);
    };
    for (int r = 0; r <= kRows; ++r) {
        std::vector<std::pair<int, int>> runs;
        if (r < kRows) {
            int c = 0;
            while (c < kColumns) {
                if (!bit(r, c)) {
                    ++c;
                    continue;
                }
                const int c0 = c;
                while (c < kColumns && bit(r, c)) ++c;
                runs.emplace_back(c0, c);
            }
        }
        std::map<std::pair<int, int>, Open> next;
        for (const auto& run : runs) {
            const auto it = open.find(run);
            next[run] = it != open.end() ? it->second : Open{r};
        }
        for (const auto& [run, o] : open) {
            if (next.find(run) == next.end())
                emitRect(run.first, run.second, o.startRow, r);
        }
        open = std::move(next);
    }
}

/// The free point nearest the arena's centre on a 10 mm grid with 40 mm clearance to every
/// obstacle and the border, facing up; the centre itself when none is free.
Pose freeStartPose(const World& w) {
    constexpr double kClearance = 0.04;
    std::vector<OrientedRect> rects;
    rects.reserve(w.objects.size());
    for (const WorldObject& o : w.objects) rects.emplace_back(o);
    std::vector<std::pair<double, Vec2>> candidates;
    for (int i = 4; i <= 96; ++i) {
        for (int j = 4; j <= 96; ++j) {
            const Vec2 p{i * 0.01, j * 0.01};
            const double dx = p.x - 0.5, dy = p.y - 0.5;
            candidates.emplace_back(dx * dx + dy * dy, p);
        }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& c : candidates) {
        bool free = true;
        for (const OrientedRect& r : rects) {
            if (r.distanceTo(c.second.x, c.second.y) < kClearance) {
                free = false;
                break;
            }
        }
        if (free)
            return {c.second.x, c.second.y, 0.5 * kPi};
    }
    return {0.5, 0.5, 0.5 * kPi};
}

}  // namespace

World importMichelWorld(const QByteArray& data, const QString& source) {
    Cursor cur(data, source);
    World w;
    w.name = QFileInfo(source).completeBaseName();
    w.width = 1.0;
    w.height = 1.0;
    w.solidBorder = true;

    const QByteArray header = cur.readLine("the header line \"obj,type\"");
    const QList<QByteArray> hf = header.split(',');
    if (hf.size() != 2)
        cur.fail(QStringLiteral("expected the header \"obj,type\" (two integers)"));
    const int hasObjects = parseInt(cur, hf[0].trimmed(), "obj flag");
    parseInt(cur, hf[1].trimmed(), "selected object type");
    if (hasObjects != 0 && hasObjects != 1)
        cur.fail(QStringLiteral("obj flag must be 0 or 1"));

    ObjectKind typeKinds[3] = {ObjectKind::Brick, ObjectKind::Cork, ObjectKind::Lamp};
    for (int t = 0; t < 3; ++t) {
        const QByteArray name = cur.readLine("an object type name").toLower();
        if (name == "brick") {
            typeKinds[t] = ObjectKind::Brick;
        } else if (name == "cork") {
            typeKinds[t] = ObjectKind::Cork;
        } else if (name == "lamp") {
            typeKinds[t] = ObjectKind::Lamp;
        } else {
            cur.fail(
                QStringLiteral("unknown object type name \"%1\" (expected brick, cork or lamp)")
                    .arg(QString::fromLatin1(name)));
        }
        parseInt(cur, cur.readLine("an object type angle"), "object type angle");
    }

    std::vector<quint32> words(static_cast<std::size_t>(kWordColumns * kRows));
    for (std::size_t i = 0; i < words.size(); ++i) {
        const QByteArray word = cur.readWord("a bitmap word");
        bool ok = false;
        const qulonglong v = word.toULongLong(&ok, 16);
        if (!ok || word.isEmpty() || v > 0xffffffffull) {
            cur.fail(
                QStringLiteral("bitmap word %1 of 8000: expected up to 8 hex digits, found \"%2\"")
                    .arg(i + 1)
                    .arg(QString::fromLatin1(word.left(20))));
        }
        words[i] = static_cast<quint32>(v);
    }
    bitmapToRects(words, w);

    bool more = hasObjects == 1;
    if (!more && !cur.atEnd())
        cur.fail(QStringLiteral("unexpected content after the bitmap (obj flag is 0)"));
    while (more) {
        if (cur.atEnd())
            cur.fail(QStringLiteral("unexpected end of file, expected an object line"));
        const QByteArray lineText = cur.readLine("an object line");
        const QList<QByteArray> f = lineText.split(',');
        if (f.size() != 5) {
            cur.fail(
                QStringLiteral("expected an object line \"type,x,y,alpha,hasNext\", found \"%1\"")
                    .arg(QString::fromLatin1(lineText.left(60))));
        }
        const int type = parseInt(cur, f[0].trimmed(), "object type");
        if (type < 0 || type > 2)
            cur.fail(QStringLiteral("object type %1 is not 0, 1 or 2").arg(type));
        const double x = parseNumber(cur, f[1].trimmed(), "x (mm)");
        const double y = parseNumber(cur, f[2].trimmed(), "y (mm)");
        const double alphaDeg = parseNumber(cur, f[3].trimmed(), "alpha (degrees)");
        const int next = parseInt(cur, f[4].trimmed(), "hasNext flag");
        if (next != 0 && next != 1)
            cur.fail(QStringLiteral("hasNext must be 0 or 1"));
        WorldObject o;
        o.kind = typeKinds[type];
        const ObjectSize s = defaultSize(o.kind);
        o.length = s.length;
        o.width = s.width;
        o.x = x / 1000.0;
        o.y = 1.0 - y / 1000.0;
        o.angle = alphaDeg == 0.0 ? 0.0 : -alphaDeg * kPi / 180.0;
        o.lampOn = true;
        const Aabb b = OrientedRect(o).bounds();
        if (b.minX < -kArenaTolerance || b.minY < -kArenaTolerance ||
            b.maxX > 1.0 + kArenaTolerance || b.maxY > 1.0 + kArenaTolerance) {
            cur.fail(QStringLiteral("%1 at (%2, %3) mm extends outside the 1000 x 1000 mm world")
                         .arg(toString(o.kind))
                         .arg(x)
                         .arg(y));
        }
        w.add(o);
        more = next == 1;
    }
    if (!cur.atEnd())
        cur.fail(QStringLiteral("unexpected content after the last object (hasNext = 0)"));

    w.robotStart = freeStartPose(w);
    const std::vector<QString> problems = w.validate();
    if (!problems.empty())
        throw InputError(source, problems.front());
    return w;
}

World importMichelWorldFile(const QString& path) {
    World w = importMichelWorld(readWholeFile(path), path);
    w.name = QFileInfo(path).completeBaseName();
    return w;
}

}  // namespace arbib
