#pragma once
// The evolution panel's list of generations: one row per generation reported, a few bytes each
// (a job of 10 runs x 1000 generations lists 10,000 rows), with the text and the path of the
// generation's best network computed when asked for.
#include <QAbstractListModel>
#include <vector>

namespace arbib {

class GenerationListModel : public QAbstractListModel {
    Q_OBJECT
public:
    using QAbstractListModel::QAbstractListModel;

    /// The job directory the listed generations belong to (their best-gen files are there).
    void setJobDirectory(const QString& outDir) { outDir_ = outDir; }
    void append(int run, int generation, double best);
    void clear();

    /// The best-gen-XXX.json file of `row` (empty for a row that does not exist).
    QString bestPath(int row) const;

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    struct Row {
        int run;
        int generation;
        double best;
    };
    std::vector<Row> rows_;
    QString outDir_;
};

}  // namespace arbib
