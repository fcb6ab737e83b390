#include "plots/LivePlots.h"

#include <qcustomplot.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "network/DiagramItems.h"
#include "plots/PlotLegend.h"

namespace arbib {

namespace {

QCustomPlot* makePlot(const QString& yLabel) {
    auto* plot = new QCustomPlot;
    plot->setNotAntialiasedElements(QCP::aeAll);
    plot->setNoAntialiasingOnDrag(true);
    plot->xAxis->setLabel(QCoreApplication::translate("arbib::LivePlots", "time (s)"));
    plot->yAxis->setLabel(yLabel);
    plot->axisRect()->setMinimumMargins(QMargins(60, 4, 8, 4));
    plot->setMinimumHeight(80);
    return plot;
}

QColor seriesColor(int i) {
    static const QColor colours[] = {
        QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
        QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127)};
    return colours[static_cast<std::size_t>(i) % 8];
}
}  // namespace

LivePlots::LivePlots(QWidget* parent)
    : QWidget(parent),
      raster_(makePlot(tr("neuron"))),
      traces_(makePlot(tr("V (mV)"))),
      sensors_(makePlot(tr("sensor"))) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Window")));
    window_ = new QDoubleSpinBox;
    window_->setRange(1.0, 300.0);
    window_->setValue(windowS_);
    window_->setSuffix(tr(" s"));
    connect(window_, &QDoubleSpinBox::valueChanged, this, &LivePlots::setWindowSeconds);
    controls->addWidget(window_);
    traceButton_ = new QToolButton;
    traceButton_->setText(tr("Traced Neurons"));
    traceButton_->setPopupMode(QToolButton::InstantPopup);
    traceButton_->setMenu(new QMenu(traceButton_));
    controls->addWidget(traceButton_);
    controls->addWidget(new QLabel(tr("Sensors")));
    sensorKind_ = new QComboBox;
    sensorKind_->addItem(tr("IR proximity"));
    sensorKind_->addItem(tr("Ambient light"));
    connect(sensorKind_, &QComboBox::currentIndexChanged, this, &LivePlots::rebuildSensorGraphs);
    controls->addWidget(sensorKind_);
    controls->addStretch();
    auto* exportButton = new QToolButton;
    exportButton->setText(tr("Export…"));
    exportButton->setToolTip(tr("Save the plots as PNG or PDF"));
    connect(exportButton, &QToolButton::clicked, this, &LivePlots::exportPlots);
    controls->addWidget(exportButton);
    layout->addLayout(controls);

    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(raster_);
    split->addWidget(traces_);
    split->addWidget(sensors_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setStretchFactor(2, 2);
    layout->addWidget(split, 1);

    spikes_ = raster_->addGraph();
    spikes_->setLineStyle(QCPGraph::lsNone);
    spikes_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, Qt::black, Qt::black, 2));
    spikes_->setAdaptiveSampling(false);
    raster_->yAxis->setRangeReversed(true);
    sensors_->yAxis2->setVisible(true);
    sensors_->yAxis2->setLabel(tr("wheel (mm/s)"));
    sensors_->yAxis2->setRange(-90, 90);
    leftWheel_ = sensors_->addGraph(sensors_->xAxis, sensors_->yAxis2);
    leftWheel_->setPen(QPen(Qt::black, 2.0));
    leftWheel_->setName(tr("left wheel"));
    rightWheel_ = sensors_->addGraph(sensors_->xAxis, sensors_->yAxis2);
    rightWheel_->setPen(QPen(QColor(120, 120, 120), 2.0, Qt::DashLine));
    rightWheel_->setName(tr("right wheel"));
    rebuildSensorGraphs();
    // The legend sits in a row of its own above the traces, laid out left to right, so it
    // never covers the data and the three plots keep the same time axis width.
    placeLegendAbove(traces_);
    raster_->installEventFilter(this);

    for (QCustomPlot* p : {raster_, traces_, sensors_}) p->xAxis->setRange(0.0, windowS_);
    replotTimer_.setInterval(kDefaultReplotIntervalMs);
    connect(&replotTimer_, &QTimer::timeout, this, &LivePlots::replotIfDirty);
    replotTimer_.start();
}

void LivePlots::setNetwork(const Network& net) {
    net_ = net;
    row_.clear();
    // Rows: sensory neurons first, then inter and reflex, then motors (the diagram's layers).
    std::vector<const Neuron*> order;
    for (int pass = 0; pass < 3; ++pass)
        for (const Neuron& n : net.neurons()) {
            const int layer = n.kind == NeuronKind::Sensory ? 0
                              : n.kind == NeuronKind::Motor ? 2
                                                            : 1;
            if (layer == pass)
                order.push_back(&n);
        }
    rowCaptions_.clear();
    rowsChanged_ = true;
    for (std::size_t i = 0; i < order.size(); ++i) {
        row_.insert(order[i]->id, static_cast<int>(i));
        rowCaptions_ << neuronCaption(*order[i]);
    }
    raster_->yAxis->setRange(-0.7, std::max<double>(1.0, static_cast<double>(order.size()) - 0.3));
    QFont small = font();
    small.setPointSizeF(7.5);
    raster_->yAxis->setTickLabelFont(small);
    updateRasterLabels();

    std::set<int> keep;
    for (int id : traced_)
        if (net.findNeuron(id))
            keep.insert(id);
    if (!userChoseTraces_ || keep.empty()) {
        keep.clear();
        for (const Neuron& n : net.neurons())
            if (n.kind == NeuronKind::Motor)
                keep.insert(n.id);
    }
    traced_ = keep;
    rebuildTraces();
    updateTraceMenu();
    clear();
}

bool LivePlots::eventFilter(QObject* watched, QEvent* event) {
    if (watched == raster_ && event->type() == QEvent::Resize)
        updateRasterLabels();
    return QWidget::eventFilter(watched, event);
}

void LivePlots::updateRasterLabels() {
    // One row per neuron, but a label only every `every` rows when the rows are lower than the
    // label font: crowded labels would print over each other. The ticks stay on every row.
    const int rows = static_cast<int>(rowCaptions_.size());
    const double plotHeight =
        std::max(20.0, static_cast<double>(raster_->height()) - 40.0);  // minus the time axis
    const double rowPx = plotHeight / std::max(1, rows);
    const double labelPx = QFontMetricsF(raster_->yAxis->tickLabelFont()).height();
    const int every = std::max(1, static_cast<int>(std::ceil(labelPx / std::max(1.0, rowPx))));
    if (every == rasterLabelEvery_ && raster_->yAxis->ticker().dynamicCast<QCPAxisTickerText>() &&
        !rowsChanged_)
        return;
    rasterLabelEvery_ = every;
    rowsChanged_ = false;
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    for (int i = 0; i < rows; ++i)
        ticker->addTick(static_cast<double>(i), i % every == 0 ? rowCaptions_[i] : QString());
    raster_->yAxis->setTicker(ticker);
    dirty_ = true;
}

int LivePlots::rasterLabelEvery() const {
    return rasterLabelEvery_;
}

void LivePlots::setTracedNeurons(const std::set<int>& ids) {
    traced_ = ids;
    userChoseTraces_ = true;
    rebuildTraces();
    updateTraceMenu();
}

void LivePlots::updateTraceMenu() {
    QMenu* menu = traceButton_->menu();
    menu->clear();
    for (const Neuron& n : net_.neurons()) {
        QAction* a = menu->addAction(tr("%1 (#%2)").arg(neuronCaption(n)).arg(n.id));
        a->setCheckable(true);
        a->setChecked(traced_.count(n.id) > 0);
        const int id = n.id;
        connect(a, &QAction::toggled, this, [this, id](bool on) {
            std::set<int> ids = traced_;
            if (on)
                ids.insert(id);
            else
                ids.erase(id);
            setTracedNeurons(ids);
        });
    }
}

void LivePlots::rebuildTraces() {
    for (QCPGraph* g : traceGraphs_) traces_->removeGraph(g);
    traceGraphs_.clear();
    traceIds_.clear();
    int i = 0;
    for (int id : traced_) {
        const Neuron* n = net_.findNeuron(id);
        if (!n)
            continue;
        QCPGraph* g = traces_->addGraph();
        g->setPen(QPen(seriesColor(i++), 1.2));
        g->setName(neuronCaption(*n));
        traceGraphs_.push_back(g);
        traceIds_.push_back(id);
    }
    traces_->yAxis->setRange(-80.0, -45.0);
    dirty_ = true;
}

void LivePlots::rebuildSensorGraphs() {
    for (QCPGraph* g : sensorGraphs_) sensors_->removeGraph(g);
    sensorGraphs_.clear();
    for (int i = 0; i < kSensorCount; ++i) {
        QCPGraph* g = sensors_->addGraph();
        g->setPen(QPen(seriesColor(i), 1.0));
        sensorGraphs_.push_back(g);
    }
    const bool ir = sensorKind_->currentIndex() == 0;
    sensors_->yAxis->setLabel(ir ? tr("IR (0..1023)") : tr("light (raw)"));
    sensors_->yAxis->setRange(0.0, ir ? 1050.0 : 520.0);
    dirty_ = true;
}

void LivePlots::setWindowSeconds(double s) {
    windowS_ = std::max(0.5, s);
    dirty_ = true;
}

void LivePlots::clear() {
    spikes_->data()->clear();
    for (QCPGraph* g : traceGraphs_) g->data()->clear();
    for (QCPGraph* g : sensorGraphs_) g->data()->clear();
    leftWheel_->data()->clear();
    rightWheel_->data()->clear();
    now_ = 0.0;
    dirty_ = true;
}

void LivePlots::addFrame(const ActivityFrame& frame) {
    if (frame.restarted)
        clear();
    for (const SpikeEvent& s : frame.spikes) {
        const auto it = row_.constFind(s.neuronId);
        if (it != row_.constEnd())
            spikes_->addData(s.timeMs / 1000.0, it.value());
    }
    const std::size_t n = frame.neuronIds.size();
    std::vector<int> column(traceIds_.size(), -1);
    for (std::size_t t = 0; t < traceIds_.size(); ++t)
        for (std::size_t j = 0; j < n; ++j)
            if (frame.neuronIds[j] == traceIds_[t])
                column[t] = static_cast<int>(j);
    const bool ir = sensorKind_->currentIndex() == 0;
    for (std::size_t k = 0; k < frame.sampleTimeS.size(); ++k) {
        const double t = frame.sampleTimeS[k];
        for (std::size_t g = 0; g < traceGraphs_.size(); ++g)
            if (column[g] >= 0)
                traceGraphs_[g]->addData(
                    t, frame.potentialsMv[k * n + static_cast<std::size_t>(column[g])]);
        const SensorFrame& s = frame.sensors[k];
        for (int i = 0; i < kSensorCount; ++i)
            sensorGraphs_[static_cast<std::size_t>(i)]->addData(t, ir ? s.ir[i] : s.light[i]);
        leftWheel_->addData(t, frame.speeds[k].left * 1000.0);
        rightWheel_->addData(t, frame.speeds[k].right * 1000.0);
        now_ = std::max(now_, t);
    }
    if (!frame.spikes.empty())
        now_ = std::max(now_, frame.spikes.back().timeMs / 1000.0);
    trim();
    dirty_ = true;
}

void LivePlots::trim() {
    const double before = now_ - 2.0 * windowS_;
    if (before <= 0.0)
        return;
    spikes_->data()->removeBefore(before);
    for (QCPGraph* g : traceGraphs_) g->data()->removeBefore(before);
    for (QCPGraph* g : sensorGraphs_) g->data()->removeBefore(before);
    leftWheel_->data()->removeBefore(before);
    rightWheel_->data()->removeBefore(before);
}

void LivePlots::setReplotInterval(int ms) {
    replotTimer_.setInterval(std::max(1, ms));
}

void LivePlots::replotIfDirty() {
    if (!dirty_ || !isVisible())
        return;
    dirty_ = false;
    const double lo = std::max(0.0, now_ - windowS_);
    for (QCustomPlot* p : {raster_, traces_, sensors_}) {
        p->xAxis->setRange(lo, lo + windowS_);
        p->replot(QCustomPlot::rpQueuedReplot);
    }
}

int LivePlots::rasterPointCount() const {
    return spikes_->dataCount();
}

int LivePlots::tracePointCount() const {
    int n = 0;
    for (QCPGraph* g : traceGraphs_) n += g->dataCount();
    return n;
}

bool LivePlots::exportFile(const QString& path, QString* error) {
    const double lo = std::max(0.0, now_ - windowS_);
    for (QCustomPlot* p : {raster_, traces_, sensors_}) {
        p->xAxis->setRange(lo, lo + windowS_);
        p->replot(QCustomPlot::rpImmediateRefresh);
    }
    const int w = 900, h = 260;
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    const bool pdf =
        QFileInfo(path).suffix().compare(QStringLiteral("pdf"), Qt::CaseInsensitive) == 0;
    bool ok = true;
    if (pdf) {
        QPdfWriter writer(&file);
        writer.setPageSize(QPageSize(QSizeF(w, 3 * h), QPageSize::Point));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setResolution(72);
        writer.setTitle(tr("ARBIB live plots"));
        QCPPainter painter(&writer);
        for (QCustomPlot* p : {raster_, traces_, sensors_}) {
            p->toPainter(&painter, w, h);
            painter.translate(0, h);
        }
    } else {
        QImage image(w, 3 * h, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        {
            QCPPainter painter(&image);
            for (QCustomPlot* p : {raster_, traces_, sensors_}) {
                p->toPainter(&painter, w, h);
                painter.translate(0, h);
            }
        }
        ok = image.save(&file, "PNG");
    }
    if (!ok || !file.commit()) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

void LivePlots::exportPlots() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export Plots"), QStringLiteral("plots.pdf"),
                                     tr("PDF documents (*.pdf);;PNG pictures (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportFile(path, &error))
        QMessageBox::critical(this, tr("Cannot export the plots"), error);
}

}  // namespace arbib
