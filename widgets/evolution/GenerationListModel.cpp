#include "evolution/GenerationListModel.h"

#include "evolution/EvolutionJob.h"

namespace arbib {

void GenerationListModel::append(int run, int generation, double best) {
    const int row = static_cast<int>(rows_.size());
    beginInsertRows(QModelIndex(), row, row);
    rows_.push_back({run, generation, best});
    endInsertRows();
}

void GenerationListModel::clear() {
    beginResetModel();
    rows_.clear();
    rows_.shrink_to_fit();
    endResetModel();
}

QString GenerationListModel::bestPath(int row) const {
    if (row < 0 || row >= static_cast<int>(rows_.size()))
        return QString();
    const Row& r = rows_[static_cast<std::size_t>(row)];
    return bestNetworkPath(outDir_, r.run, r.generation);
}

int GenerationListModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

QVariant GenerationListModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= static_cast<int>(rows_.size()))
        return QVariant();
    const Row& r = rows_[static_cast<std::size_t>(index.row())];
    if (role == Qt::DisplayRole)
        return tr("run %1, generation %2: best %3").arg(r.run).arg(r.generation).arg(r.best, 0, 'g', 5);
    if (role == Qt::ToolTipRole)
        return bestPath(index.row());
    return QVariant();
}

}  // namespace arbib
