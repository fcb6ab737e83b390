#pragma once
// The two item types of the network diagram (Qt's Elastic Nodes and Diagram Scene examples):
// a NeuronItem per neuron and a SynapseItem per synapse. Items carry only what they draw and
// the id of what they stand for; the network itself lives in NetworkDocument.
#include <QGraphicsItem>
#include <QList>

#include "network/Network.h"

namespace arbib {

class SynapseItem;

/// A neuron drawn by kind: sensory neurons as circles (IR red, light yellow; dashed outline in
/// inverse mode) labelled with their sensor position, interneurons as blue circles, reflex
/// interneurons as orange diamonds, motor neurons as green squares labelled LF/LR/RF/RR.
/// Flashes (a bright halo) when the neuron has just fired.
class NeuronItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };
    static constexpr double kRadius = 20.0;

    explicit NeuronItem(const Neuron& neuron);
    int type() const override { return Type; }
    int neuronId() const { return id_; }
    NeuronKind kind() const { return kind_; }
    /// The short text inside the shape ("IR 3", "L 5", "LF", "12").
    QString caption() const { return caption_; }

    void addSynapse(SynapseItem* s) { synapses_ << s; }
    /// 0 = idle, 1 = just fired; painted as a halo.
    void setFlash(double level);
    double flash() const { return flash_; }

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
               QWidget* widget) override;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    int id_;
    NeuronKind kind_;
    SensorType sensor_;
    SensorMode mode_;
    QString caption_;
    QString label_;
    double flash_ = 0.0;
    QList<SynapseItem*> synapses_;
};

/// A synapse as an arrow from its presynaptic to its postsynaptic neuron: dark green when
/// excitatory, red when inhibitory, line width growing with |weight|; the delay is written on
/// it when above 1. Opposite synapses between one pair are drawn side by side.
class SynapseItem : public QGraphicsItem {
public:
    enum { Type = UserType + 2 };
    SynapseItem(const Synapse& synapse, NeuronItem* pre, NeuronItem* post);
    int type() const override { return Type; }
    int synapseId() const { return id_; }
    double weightMv() const { return weightMv_; }
    NeuronItem* preItem() const { return pre_; }
    NeuronItem* postItem() const { return post_; }

    /// Recomputes the geometry after a neuron moved.
    void adjust();
    QColor color() const;
    double penWidth() const;

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
               QWidget* widget) override;

private:
    QPainterPath path() const;
    int id_;
    double weightMv_;
    int delaySteps_;
    NeuronItem* pre_;
    NeuronItem* post_;
    QPointF from_, to_, control_;
    bool loop_ = false;
};

/// The caption of a neuron as the diagram shows it.
QString neuronCaption(const Neuron& n);

}  // namespace arbib
