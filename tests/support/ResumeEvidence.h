#pragma once
// Evidence that a resumed evolution job continued from its checkpoints instead of starting
// again. A restarted job reaches the same final files, so comparing them proves nothing; this
// is taken before the resume and checked after it: every run's first computed generation must
// be its checkpoint's plus one (0 without a checkpoint, none for a finished run), and the best
// networks of the generations up to the checkpoint, and the checkpoint of a finished run, must
// not be written again (they are stamped with an old modification time that any write would
// replace). It reads only the job's files (docs/evolution.md, "Files written by `arbib
// evolve`"), so the CLI tests, which do not link arbib-core, use it too.
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <map>
#include <vector>

namespace arbib::testsupport {

class ResumeEvidence {
public:
    /// Reads the job in `dir` (config.json and each run's checkpoint.json) and stamps the files
    /// a correct resume leaves alone.
    explicit ResumeEvidence(const QString& dir) {
        const QJsonObject config = readJson(QDir(dir).filePath(QStringLiteral("config.json")));
        const int runs = config.value(QStringLiteral("runs")).toInt();
        generations_ = config.value(QStringLiteral("generations")).toInt();
        for (int r = 0; r < runs; ++r) {
            const QDir run(
                QDir(dir).filePath(QStringLiteral("run-%1").arg(r, 2, 10, QLatin1Char('0'))));
            const QString checkpoint = run.filePath(QStringLiteral("checkpoint.json"));
            const QJsonValue g = readJson(checkpoint).value(QStringLiteral("generation"));
            const int saved = g.isDouble() ? g.toInt() : -1;
            checkpoint_.push_back(saved);
            for (int k = 0; k <= saved; ++k) {
                stamp(run.filePath(
                    QStringLiteral("best-gen-%1.json").arg(k, 3, 10, QLatin1Char('0'))));
            }
            if (saved == generations_ - 1)
                stamp(checkpoint);
        }
    }

    int runs() const { return static_cast<int>(checkpoint_.size()); }
    /// The generation of run r's checkpoint before the resume; -1 when it had none.
    int checkpointGeneration(int run) const { return checkpoint_[static_cast<std::size_t>(run)]; }
    /// Files stamped (that the resume must not write).
    int stampedCount() const { return static_cast<int>(stamped_.size()); }
    /// Whether every run was finished (a resume must compute nothing).
    bool finished() const {
        for (int g : checkpoint_) {
            if (g != generations_ - 1)
                return false;
        }
        return runs() > 0;
    }

    /// What the resume did wrong, given the first generation it computed in each run (runs in
    /// which it computed nothing absent); empty when it continued every run correctly.
    QString problems(const std::map<int, int>& firstComputed) const {
        QStringList out;
        for (int r = 0; r < runs(); ++r) {
            const int saved = checkpointGeneration(r);
            const auto it = firstComputed.find(r);
            if (saved == generations_ - 1) {
                if (it != firstComputed.end()) {
                    out << QStringLiteral("run %1 was finished, yet generation %2 was computed")
                               .arg(r)
                               .arg(it->second);
                }
            } else if (it == firstComputed.end() || it->second != saved + 1) {
                out << QStringLiteral("run %1: checkpoint at generation %2, first computed %3")
                           .arg(r)
                           .arg(saved)
                           .arg(it == firstComputed.end() ? QStringLiteral("none")
                                                          : QString::number(it->second));
            }
        }
        for (const QString& f : unstampable_) out << QStringLiteral("%1 was missing").arg(f);
        for (const QString& f : stamped_) {
            if (QFileInfo(f).lastModified() != stampTime())
                out << QStringLiteral("%1 was written again").arg(f);
        }
        return out.join(QStringLiteral("; "));
    }

private:
    static QDateTime stampTime() { return QDateTime::fromSecsSinceEpoch(978307200); }  // 2001

    static QJsonObject readJson(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object()
                                           : QJsonObject();
    }

    void stamp(const QString& path) {
        QFile f(path);
        if (f.open(QIODevice::ReadOnly) &&
            f.setFileTime(stampTime(), QFileDevice::FileModificationTime)) {
            stamped_ << path;
        } else {
            unstampable_ << path;
        }
    }

    int generations_ = 0;
    std::vector<int> checkpoint_;
    QStringList stamped_;
    QStringList unstampable_;
};

}  // namespace arbib::testsupport
