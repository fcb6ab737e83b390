#include "figures/Figures.h"

#include <qcustomplot.h>
#include <QBuffer>
#include <QDir>
#include <QPainter>
#include <QPainterPath>
#include <QRadialGradient>
#include <algorithm>
#include <cmath>
#include <map>

#include "util/AtomicFile.h"
#include "util/InputError.h"

namespace arbib {

namespace {

constexpr double kPi = 3.14159265358979323846;
const QColor kExcitatory(31, 111, 180);
const QColor kInhibitory(214, 39, 40);
const QColor kInk(40, 40, 40);

QColor kindColor(NeuronKind k) {
    switch (k) {
        case NeuronKind::Sensory:
            return QColor(170, 220, 160);
        case NeuronKind::Inter:
            return QColor(200, 215, 235);
        case NeuronKind::Reflex:
            return QColor(250, 200, 130);
        case NeuronKind::Motor:
            return QColor(215, 190, 230);
    }
    return Qt::white;
}

QString motorShortName(MotorRole r) {
    switch (r) {
        case MotorRole::LeftForward:
            return QStringLiteral("left fwd");
        case MotorRole::LeftReverse:
            return QStringLiteral("left rev");
        case MotorRole::RightForward:
            return QStringLiteral("right fwd");
        case MotorRole::RightReverse:
            return QStringLiteral("right rev");
    }
    return QString();
}

/// The caption under a neuron's circle: "[5] IR direct", "reflex", "right fwd".
QString neuronCaption(const Neuron& n) {
    switch (n.kind) {
        case NeuronKind::Sensory:
            return QStringLiteral("[%1] %2 %3")
                .arg(n.sensorPosition)
                .arg(n.sensor == SensorType::Ir ? QStringLiteral("IR") : QStringLiteral("light"),
                     n.mode == SensorMode::Direct ? QStringLiteral("direct")
                                                  : QStringLiteral("inverse"));
        case NeuronKind::Reflex:
            return QStringLiteral("reflex");
        case NeuronKind::Motor:
            return motorShortName(n.motor);
        case NeuronKind::Inter:
            break;
    }
    return QString();
}

void drawTitle(QPainter& p, const QRect& area, const QString& title) {
    QFont f = p.font();
    f.setPixelSize(18);
    f.setBold(true);
    p.setFont(f);
    p.setPen(kInk);
    p.drawText(area, Qt::AlignHCenter | Qt::AlignVCenter, title);
}

QImage blankImage(QSize size) {
    QImage img(size, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::white);
    return img;
}

void drawArrowHead(QPainter& p, QPointF tip, QPointF from, double len) {
    const QPointF d = tip - from;
    const double l = std::hypot(d.x(), d.y());
    if (l <= 0.0)
        return;
    const QPointF u = d / l, v(-u.y(), u.x());
    const QPointF pts[3] = {tip, tip - u * len + v * (0.45 * len),
                            tip - u * len - v * (0.45 * len)};
    p.drawPolygon(pts, 3);
}

/// Positions of the neurons (by id) in `area`: sensory row, one or two middle rows, motor row.
std::map<int, QPointF> layoutNetwork(const Network& net, const QRectF& area) {
    std::vector<const Neuron*> sensory, middle, motor;
    for (const Neuron& n : net.neurons()) {
        if (n.kind == NeuronKind::Sensory)
            sensory.push_back(&n);
        else if (n.kind == NeuronKind::Motor)
            motor.push_back(&n);
        else
            middle.push_back(&n);
    }
    std::stable_sort(sensory.begin(), sensory.end(), [](const Neuron* a, const Neuron* b) {
        return a->sensorPosition < b->sensorPosition;
    });
    std::stable_sort(motor.begin(), motor.end(), [](const Neuron* a, const Neuron* b) {
        return static_cast<int>(a->motor) < static_cast<int>(b->motor);
    });
    std::map<int, QPointF> pos;
    auto placeRow = [&](const std::vector<const Neuron*>& row, double y) {
        const double n = static_cast<double>(row.size());
        for (std::size_t i = 0; i < row.size(); ++i) {
            pos[row[i]->id] =
                QPointF(area.left() + area.width() * (static_cast<double>(i) + 0.5) / n, y);
        }
    };
    placeRow(sensory, area.top() + 0.08 * area.height());
    placeRow(motor, area.bottom() - 0.08 * area.height());
    // Middle neurons: ordered by the mean x of their placed neighbours, so that chains from
    // a sensor to a motor run roughly vertically; split into two rows when crowded.
    std::vector<std::pair<double, const Neuron*>> keyed;
    for (const Neuron* n : middle) {
        double sum = 0.0;
        int count = 0;
        for (const Synapse& s : net.synapses()) {
            const int other = s.pre == n->id ? s.post : (s.post == n->id ? s.pre : 0);
            const auto it = pos.find(other);
            if (other != 0 && it != pos.end()) {
                sum += it->second.x();
                ++count;
            }
        }
        keyed.emplace_back(count > 0 ? sum / count : area.center().x(), n);
    }
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<const Neuron*> ordered;
    for (const auto& k : keyed) ordered.push_back(k.second);
    if (ordered.size() <= 7) {
        placeRow(ordered, area.center().y());
    } else {
        std::vector<const Neuron*> upper, lower;
        for (std::size_t i = 0; i < ordered.size(); ++i)
            (i % 2 == 0 ? upper : lower).push_back(ordered[i]);
        placeRow(upper, area.top() + 0.38 * area.height());
        placeRow(lower, area.top() + 0.62 * area.height());
    }
    return pos;
}

void drawWorld(QPainter& p, const World& world, const std::function<QPointF(double, double)>& map,
               double scale) {
    for (const WorldObject& o : world.objects) {
        if (o.kind != ObjectKind::Lamp || !o.lampOn)
            continue;
        const QPointF c = map(o.x, o.y);
        QRadialGradient g(c, 0.15 * scale);
        g.setColorAt(0.0, QColor(255, 230, 90, 170));
        g.setColorAt(1.0, QColor(255, 230, 90, 0));
        p.setPen(Qt::NoPen);
        p.setBrush(g);
        p.drawEllipse(c, 0.15 * scale, 0.15 * scale);
    }
    for (const WorldObject& o : world.objects) {
        QColor c(90, 100, 120);
        switch (o.kind) {
            case ObjectKind::Wall:
                c = QColor(110, 110, 110);
                break;
            case ObjectKind::Brick:
                c = QColor(165, 72, 45);
                break;
            case ObjectKind::Lamp:
                c = o.lampOn ? QColor(240, 200, 0) : QColor(150, 140, 70);
                break;
            case ObjectKind::Cork:
                c = QColor(210, 180, 140);
                break;
            case ObjectKind::Rect:
                break;
        }
        const QPointF ctr = map(o.x, o.y);
        p.save();
        p.translate(ctr);
        p.rotate(-o.angle * 180.0 / kPi);  // image y points down
        if (o.solid) {
            p.setPen(QPen(c.darker(140), 1.0));
            p.setBrush(c);
        } else {  // a marker: dashed outline only
            p.setPen(QPen(c.darker(120), 1.2, Qt::DashLine));
            p.setBrush(Qt::NoBrush);
        }
        p.drawRect(QRectF(-0.5 * o.length * scale, -0.5 * o.width * scale, o.length * scale,
                          o.width * scale));
        p.restore();
    }
}

QImage plotImage(QCustomPlot& plot, QSize size) {
    plot.resize(size);
    plot.replot();
    return plot.toPixmap(size.width(), size.height()).toImage();
}

}  // namespace

QImage renderNetworkFigure(const Network& net, const QString& title, QSize size) {
    QImage img = blankImage(size);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const double w = size.width(), h = size.height();
    drawTitle(p, QRect(0, 0, size.width(), 40), title);
    const QRectF area(20, 50, w - 40, h - 130);
    const std::map<int, QPointF> pos = layoutNetwork(net, area);
    std::size_t widest = 4;
    std::map<double, std::size_t> rows;
    for (const auto& kv : pos) ++rows[kv.second.y()];
    for (const auto& kv : rows) widest = std::max(widest, kv.second);
    const double radius = std::clamp(0.32 * area.width() / static_cast<double>(widest), 12.0, 30.0);

    QFont small = p.font();
    small.setPixelSize(12);
    // Synapses first, so the circles cover the arrows' tails.
    for (const Synapse& s : net.synapses()) {
        const auto a = pos.find(s.pre), b = pos.find(s.post);
        if (s.postSynapse || a == pos.end() || b == pos.end())
            continue;
        const QPointF pa = a->second, pb = b->second;
        const QPointF d = pb - pa;
        const double len = std::hypot(d.x(), d.y());
        if (len <= 2 * radius)
            continue;
        const QPointF u = d / len, v(-u.y(), u.x());
        // Bend every arrow a little to its left, so that a -> b and b -> a stay apart.
        const double bend = std::min(0.12 * len, 40.0);
        const QPointF ctrl = 0.5 * (pa + pb) + v * bend;
        auto toward = [](QPointF from, QPointF to, double r) {
            const QPointF e = to - from;
            const double l = std::hypot(e.x(), e.y());
            return l > 0.0 ? from + e * (r / l) : from;
        };
        const QPointF start = toward(pa, ctrl, radius);
        const QPointF end = toward(pb, ctrl, radius + 2.0);
        const QColor c = s.weightMv >= 0.0 ? kExcitatory : kInhibitory;
        const double width = 1.0 + 2.0 * std::min(1.0, std::abs(s.weightMv) / 30.0);
        QPainterPath path(start);
        path.quadTo(ctrl, end);
        p.setPen(QPen(c, width));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        p.setPen(Qt::NoPen);
        p.setBrush(c);
        drawArrowHead(p, end, ctrl, 11.0);
        p.setFont(small);
        p.setPen(c.darker(130));
        const QPointF mid = path.pointAtPercent(0.5);
        p.drawText(QRectF(mid.x() - 40, mid.y() - 16, 80, 14), Qt::AlignCenter,
                   QStringLiteral("%1%2/%3")
                       .arg(s.weightMv >= 0.0 ? QStringLiteral("+") : QString())
                       .arg(s.weightMv, 0, 'f', 0)
                       .arg(s.delaySteps));
    }
    QFont bold = p.font();
    bold.setPixelSize(15);
    bold.setBold(true);
    for (const Neuron& n : net.neurons()) {
        const QPointF c = pos.at(n.id);
        p.setPen(QPen(kInk, 1.5));
        p.setBrush(kindColor(n.kind));
        p.drawEllipse(c, radius, radius);
        p.setFont(bold);
        p.drawText(QRectF(c.x() - radius, c.y() - radius, 2 * radius, 2 * radius), Qt::AlignCenter,
                   QString::number(n.id));
        const QString caption = neuronCaption(n);
        if (!caption.isEmpty()) {
            p.setFont(small);
            const double dy = n.kind == NeuronKind::Sensory ? -radius - 16 : radius + 2;
            p.drawText(QRectF(c.x() - 70, c.y() + dy, 140, 14), Qt::AlignCenter, caption);
        }
    }
    // Legend.
    p.setFont(small);
    double x = 20;
    const double y = h - 40;
    const std::pair<NeuronKind, QString> kinds[] = {
        {NeuronKind::Sensory, QStringLiteral("sensory")},
        {NeuronKind::Inter, QStringLiteral("interneuron")},
        {NeuronKind::Reflex, QStringLiteral("reflex interneuron")},
        {NeuronKind::Motor, QStringLiteral("motor")}};
    for (const auto& [kind, name] : kinds) {
        p.setPen(QPen(kInk, 1.0));
        p.setBrush(kindColor(kind));
        p.drawEllipse(QPointF(x + 7, y + 7), 7, 7);
        p.drawText(QRectF(x + 18, y, 130, 14), Qt::AlignLeft | Qt::AlignVCenter, name);
        x += 150;
    }
    for (const auto& [color, name] :
         {std::pair<QColor, QString>{kExcitatory, QStringLiteral("excitatory")},
          std::pair<QColor, QString>{kInhibitory, QStringLiteral("inhibitory")}}) {
        p.setPen(QPen(color, 2.5));
        p.drawLine(QPointF(x, y + 7), QPointF(x + 24, y + 7));
        p.setPen(kInk);
        p.drawText(QRectF(x + 30, y, 90, 14), Qt::AlignLeft | Qt::AlignVCenter, name);
        x += 110;
    }
    p.setPen(kInk);
    p.drawText(QRectF(20, y + 18, w - 40, 14), Qt::AlignLeft | Qt::AlignVCenter,
               QStringLiteral("arrow labels: weight (mV) / delay (neuron steps); [n] = sensor "
                              "position on the Khepera"));
    return img;
}

QImage renderPathFigure(const World& world, const std::vector<StepRecord>& trace,
                        const QString& title, QSize size) {
    QImage img = blankImage(size);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    drawTitle(p, QRect(0, 0, size.width(), 40), title);
    const double margin = 20.0;
    const double availW = size.width() - 2 * margin, availH = size.height() - 40 - 2 * margin;
    const double scale = std::min(availW / world.width, availH / world.height);
    const double x0 = margin + 0.5 * (availW - world.width * scale);
    const double y0 = 40 + margin + 0.5 * (availH - world.height * scale);
    const auto map = [=](double x, double y) {
        return QPointF(x0 + x * scale, y0 + (world.height - y) * scale);
    };
    p.setPen(QPen(QColor(70, 70, 70), 2.0));
    p.setBrush(QColor(246, 244, 236));
    p.drawRect(QRectF(map(0.0, world.height), map(world.width, 0.0)));
    drawWorld(p, world, map, scale);

    const std::size_t n = trace.size();
    for (std::size_t i = 1; i < n; ++i) {
        const double f = static_cast<double>(i) / static_cast<double>(n);
        p.setPen(QPen(QColor::fromHsvF(static_cast<float>(0.66 * (1.0 - f)), 0.85f, 0.85f), 1.6));
        p.drawLine(map(trace[i - 1].pose.x, trace[i - 1].pose.y),
                   map(trace[i].pose.x, trace[i].pose.y));
    }
    const double robotR = 0.0275 * scale;
    auto drawRobot = [&](const Pose& pose, const QColor& c, bool filled) {
        const QPointF ctr = map(pose.x, pose.y);
        p.setPen(QPen(c, 2.0));
        p.setBrush(filled ? QBrush(c) : QBrush(Qt::NoBrush));
        p.drawEllipse(ctr, robotR, robotR);
        p.setPen(QPen(filled ? Qt::white : c, 2.0));
        p.drawLine(ctr, ctr + QPointF(std::cos(pose.theta), -std::sin(pose.theta)) * robotR);
    };
    if (n > 0) {
        drawRobot(trace.front().pose, QColor(30, 60, 200), false);
        drawRobot(trace.back().pose, QColor(200, 30, 30), true);
    }
    QFont small = p.font();
    small.setPixelSize(12);
    p.setFont(small);
    p.setPen(kInk);
    p.drawText(QRectF(margin, size.height() - margin + 2, availW, 16), Qt::AlignCenter,
               QStringLiteral("%1 steps; trail blue (start, open circle) to red (end, filled); "
                              "%2 x %3 m")
                   .arg(n)
                   .arg(world.width)
                   .arg(world.height));
    return img;
}

QImage renderMotorSpikeFigure(const Network& net, const std::vector<SpikeEvent>& spikes,
                              double controlPeriodMs, int maxSteps, const QString& title,
                              QSize size) {
    std::vector<const Neuron*> motors;
    for (const Neuron& n : net.neurons()) {
        if (n.kind == NeuronKind::Motor)
            motors.push_back(&n);
    }
    std::stable_sort(motors.begin(), motors.end(), [](const Neuron* a, const Neuron* b) {
        return static_cast<int>(a->motor) < static_cast<int>(b->motor);
    });
    QCustomPlot plot;
    plot.setBackground(Qt::white);
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(
        0, 0, new QCPTextElement(&plot, title, QFont(QString(), 13, QFont::Bold)));
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    const QColor colors[4] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
                              QColor(148, 103, 189)};
    for (std::size_t row = 0; row < motors.size(); ++row) {
        const Neuron& m = *motors[row];
        const double y = static_cast<double>(motors.size() - 1 - row);
        ticker->addTick(y, QStringLiteral("%1 (%2)").arg(m.id).arg(motorShortName(m.motor)));
        QVector<double> xs, ys;
        for (const SpikeEvent& s : spikes) {
            const double step = s.timeMs / controlPeriodMs;
            if (s.neuronId == m.id && step < maxSteps) {
                xs.push_back(step);
                ys.push_back(y);
            }
        }
        QCPGraph* g = plot.addGraph();
        g->setLineStyle(QCPGraph::lsNone);
        QPainterPath tick;
        tick.moveTo(0, -3);
        tick.lineTo(0, 3);
        QPen pen(colors[row % 4], 1.0);
        pen.setCosmetic(true);
        g->setScatterStyle(QCPScatterStyle(tick, pen, Qt::NoBrush, 26));
        g->setData(xs, ys, true);
        g->setName(QStringLiteral("%1 spikes").arg(xs.size()));
    }
    plot.yAxis->setTicker(ticker);
    plot.yAxis->setRange(-0.7, static_cast<double>(motors.size()) - 0.3);
    plot.yAxis->grid()->setVisible(false);
    plot.xAxis->setRange(0, maxSteps);
    plot.xAxis->setLabel(QStringLiteral("sample (control step of %1 ms)").arg(controlPeriodMs));
    plot.yAxis->setLabel(QStringLiteral("motor neuron"));
    return plotImage(plot, size);
}

QImage renderFitnessFigure(const FitnessHistory& history, const QString& title, QSize size) {
    QCustomPlot plot;
    plot.setBackground(Qt::white);
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(
        0, 0, new QCPTextElement(&plot, title, QFont(QString(), 13, QFont::Bold)));
    QVector<double> g, best, mean;
    for (std::size_t i = 0; i < history.generation.size(); ++i) {
        g.push_back(history.generation[i]);
        best.push_back(history.best[i]);
        mean.push_back(history.mean[i]);
    }
    QCPGraph* b = plot.addGraph();
    b->setName(QStringLiteral("best a_j"));
    b->setPen(QPen(QColor(214, 39, 40), 2.0));
    b->setData(g, best, true);
    QCPGraph* m = plot.addGraph();
    m->setName(QStringLiteral("mean a_j"));
    m->setPen(QPen(QColor(31, 119, 180), 2.0));
    m->setData(g, mean, true);
    if (g.size() == 1) {
        b->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 7));
        m->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 7));
    }
    plot.rescaleAxes();
    const QCPRange yr = plot.yAxis->range();
    const double pad = std::max(0.05, 0.08 * yr.size());
    plot.yAxis->setRange(yr.lower - pad, yr.upper + pad);
    plot.xAxis->setRange(-0.5, std::max(1.0, g.isEmpty() ? 1.0 : g.back() + 0.5));
    plot.xAxis->setLabel(QStringLiteral("generation"));
    plot.yAxis->setLabel(QStringLiteral("scaled accumulator value a_j"));
    plot.legend->setVisible(true);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    return plotImage(plot, size);
}

void writePng(const QString& path, const QImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (image.isNull() || !image.save(&buffer, "PNG"))
        throw InputError(path, QStringLiteral("could not encode the image as PNG"));
    writeFileAtomically(path, bytes);
}

QStringList reproductionFigureFiles(int run) {
    const QString base = QStringLiteral("figures/run-%1-").arg(run, 2, 10, QLatin1Char('0'));
    return {base + QStringLiteral("network.png"), base + QStringLiteral("path.png"),
            base + QStringLiteral("spikes.png"), base + QStringLiteral("fitness.png")};
}

void writeReproductionFigures(const QString& outDir, const World& world,
                              const EvolutionConfig& config, const ReproductionRunResult& r,
                              const FitnessHistory& history) {
    const QDir dir(outDir);
    if (!QDir().mkpath(dir.filePath(QStringLiteral("figures"))))
        throw InputError(dir.filePath(QStringLiteral("figures")),
                         QStringLiteral("cannot create the directory"));
    const QStringList files = reproductionFigureFiles(r.run);
    const QString run = QStringLiteral("run %1").arg(r.run);
    writePng(dir.filePath(files[0]),
             renderNetworkFigure(r.pruning.network,
                                 QStringLiteral("Figure 2: %1, best network pruned (%2 of %3 "
                                                "neurons, motor neurons not counted)")
                                     .arg(run)
                                     .arg(r.pruning.neuronsAfter)
                                     .arg(r.pruning.neuronsBefore)));
    writePng(dir.filePath(files[1]),
             renderPathFigure(world, r.trace,
                              QStringLiteral("Figure 3: %1 in %2, %3")
                                  .arg(run, world.name, toString(r.report.behaviour))));
    const double periodMs = config.evaluation.controlPeriodS * 1000.0;
    writePng(dir.filePath(files[2]),
             renderMotorSpikeFigure(r.best, r.spikes, periodMs, 1000,
                                    QStringLiteral("Figure 4: %1, motor neuron spikes, first "
                                                   "1000 samples")
                                        .arg(run)));
    writePng(dir.filePath(files[3]),
             renderFitnessFigure(history, QStringLiteral("%1: fitness over generations").arg(run)));
}

}  // namespace arbib
