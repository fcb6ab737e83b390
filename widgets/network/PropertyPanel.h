#pragma once
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QStackedWidget;

namespace arbib {

class NetworkDocument;

/// Edits the selected neuron (kind, sensor type, position and mode, motor role, label, the
/// leaky integrate-and-fire parameters) or synapse (weight, delay). Every change pushes a
/// ChangeNeuronCommand / ChangeSynapseCommand; the fields follow the document (undo included).
class PropertyPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertyPanel(NetworkDocument* doc, QWidget* parent = nullptr);

    /// What to edit: a neuron id, a synapse id, or neither (0, 0).
    void showItem(int neuronId, int synapseId);
    int neuronId() const { return neuronId_; }
    int synapseId() const { return synapseId_; }

    QDoubleSpinBox* weightBox() const { return weight_; }
    QSpinBox* delayBox() const { return delay_; }
    QDoubleSpinBox* thresholdBox() const { return threshold_; }
    QComboBox* modeBox() const { return mode_; }

private:
    QWidget* buildNeuronPage();
    QWidget* buildSynapsePage();
    void refresh();
    void neuronEdited();
    void synapseEdited();

    NetworkDocument* doc_;
    int neuronId_ = 0;
    int synapseId_ = 0;
    QStackedWidget* pages_ = nullptr;

    QLabel* neuronTitle_ = nullptr;
    QComboBox* kind_ = nullptr;
    QComboBox* sensor_ = nullptr;
    QSpinBox* position_ = nullptr;
    QComboBox* mode_ = nullptr;
    QComboBox* motor_ = nullptr;
    QLineEdit* label_ = nullptr;
    QDoubleSpinBox* resting_ = nullptr;
    QDoubleSpinBox* threshold_ = nullptr;
    QDoubleSpinBox* reset_ = nullptr;
    QDoubleSpinBox* tau_ = nullptr;
    QDoubleSpinBox* refractory_ = nullptr;
    QDoubleSpinBox* gain_ = nullptr;
    QWidget* sensoryFields_ = nullptr;
    QWidget* motorFields_ = nullptr;

    QLabel* synapseTitle_ = nullptr;
    QDoubleSpinBox* weight_ = nullptr;
    QSpinBox* delay_ = nullptr;
};

}  // namespace arbib
