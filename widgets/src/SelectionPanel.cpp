// The selection dock.
#include "hv/widgets/SelectionPanel.h"

#include "hv/core/Error.h"
#include "hv/core/TeacherStudentComparison.h"
#include "hv/widgets/KeptViews.h"
#include "hv/widgets/StudioDocument.h"

#include "hv/core/VirtualCameraRig.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cstdlib>

namespace hv::widgets {
namespace {
// UNIFORM exists for 1, 3, 9, 15 and 25 views only: the nearest of those.
int nearestUniform(int n) {
  int best = 1;
  for (int u : {1, 3, 9, 15, 25}) {
    if (std::abs(u - n) < std::abs(best - n)) best = u;
  }
  return best;
}
}  // namespace

SelectionPanel::SelectionPanel(StudioDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  // A grid rather than a form: a form in a scrolled, word-wrapping panel let its rows be squashed.
  auto* form = new QGridLayout();
  auto addRow = [this, form](const QString& label, QWidget* field, QLayout* fields = nullptr) {
    const int row = form->rowCount();
    form->addWidget(new QLabel(label, this), row, 0);
    if (field) form->addWidget(field, row, 1);
    if (fields) form->addLayout(fields, row, 1);
  };
  form->setColumnStretch(1, 1);
  selector_ = new QComboBox(this);
  selector_->setObjectName("selector");
  selector_->addItem(tr("Student (LIGHT)"), "student");
  selector_->addItem(tr("Teacher (SELECT)"), "teacher");
  selector_->addItem(tr("Uniform"), "uniform");
  selector_->addItem(tr("Random"), "random");
  addRow(tr("Selector"), selector_);
  auto* row = new QHBoxLayout();
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(1, VirtualCameraRig::kGridViews);
  views_ = new QSpinBox(this);
  views_->setObjectName("views");
  views_->setRange(1, VirtualCameraRig::kGridViews);
  row->addWidget(slider_);
  row->addWidget(views_);
  addRow(tr("Views N"), nullptr, row);
  fusion_ = new QComboBox(this);
  fusion_->setObjectName("fusion");
  fusion_->addItem(tr("Confidence-weighted"), "confidence");
  fusion_->addItem(tr("Plain mean"), "mean");
  addRow(tr("Fusion"), fusion_);
  compare_ = new QCheckBox(tr("Compare teacher and student"), this);
  compare_->setObjectName("compareMode");
  compare_->setToolTip(tr("Cameras both pick: white; only the teacher: cyan; only the student: orange"));
  form->addWidget(compare_, form->rowCount(), 0, 1, 2);
  layout->addLayout(form);
  result_ = new QLabel(this);
  result_->setObjectName("selectionResult");
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(result_);
  model_ = new QLabel(this);
  model_->setObjectName("modelLabel");
  model_->setWordWrap(true);
  layout->addWidget(model_);
  layout->addStretch();

  QSettings settings;
  SelectionOptions saved;
  saved.selector = selectorFromName(settings.value("selection/selector", "student").toString().toStdString());
  saved.views = settings.value("selection/views", 3).toInt();
  saved.fusion = fusionFromName(settings.value("selection/fusion", "confidence").toString().toStdString());
  setOptions(saved);

  connect(slider_, &QSlider::valueChanged, views_, &QSpinBox::setValue);
  connect(views_, qOverload<int>(&QSpinBox::valueChanged), this, &SelectionPanel::changed);
  connect(selector_, qOverload<int>(&QComboBox::currentIndexChanged), this, &SelectionPanel::changed);
  connect(fusion_, qOverload<int>(&QComboBox::currentIndexChanged), this, &SelectionPanel::changed);
  connect(compare_, &QCheckBox::toggled, document_, &StudioDocument::setCompareMode);
  document_->setSelectionOptions(options());

  connect(document_, &StudioDocument::frameChanged, this, &SelectionPanel::refreshResult);
  connect(document_, &StudioDocument::analysisReady, this, &SelectionPanel::refreshResult);
  connect(document_, &StudioDocument::analysisFailed, this, &SelectionPanel::refreshResult);
  connect(document_, &StudioDocument::selectionChanged, this, &SelectionPanel::refreshResult);
  connect(document_, &StudioDocument::modelChanged, this, &SelectionPanel::refreshModel);
  refreshModel();
}

SelectionOptions SelectionPanel::options() const {
  SelectionOptions o;
  o.selector = selectorFromName(selector_->currentData().toString().toStdString());
  o.views = views_->value();
  o.fusion = fusionFromName(fusion_->currentData().toString().toStdString());
  if (o.selector == Selector::Uniform) o.views = nearestUniform(o.views);
  return o;
}

void SelectionPanel::setOptions(const SelectionOptions& o) {
  updating_ = true;
  selector_->setCurrentIndex(selector_->findData(QString::fromStdString(selectorName(o.selector))));
  views_->setValue(o.views);
  slider_->setValue(o.views);
  fusion_->setCurrentIndex(fusion_->findData(QString::fromStdString(fusionName(o.fusion))));
  updating_ = false;
}

void SelectionPanel::changed() {
  if (updating_) return;
  const SelectionOptions o = options();
  if (o.views != views_->value()) {  // uniform snapped N: show the N that is used
    setOptions(o);
  }
  slider_->blockSignals(true);
  slider_->setValue(views_->value());
  slider_->blockSignals(false);
  QSettings settings;
  settings.setValue("selection/selector", QString::fromStdString(selectorName(o.selector)));
  settings.setValue("selection/views", o.views);
  settings.setValue("selection/fusion", QString::fromStdString(fusionName(o.fusion)));
  document_->setSelectionOptions(o);
}

void SelectionPanel::refreshModel() {
  model_->setText(tr("<small>Model: %1</small>").arg(document_->modelDescription()));
  refreshResult();
}

void SelectionPanel::refreshResult() {
  result_->setToolTip(QString());
  if (!document_->isOpen()) {
    result_->clear();
    return;
  }
  const FrameAnalysis* a = document_->currentAnalysis();
  if (!a) {
    const QString failure = document_->analysisFailure(document_->frameIndex());
    result_->setText(failure.isEmpty() ? tr("Analysing\u2026") : tr("<b>No estimate:</b> %1").arg(failure));
    return;
  }
  const SelectionOptions options = document_->selectionOptions();
  Estimate estimate;
  std::optional<TeacherStudentComparison> comparison;
  try {
    estimate = select(*a, options);
    comparison = TeacherStudentComparison::of(*a, options);
  } catch (const Error& e) {
    result_->setText(tr("<b>%1</b>").arg(QString::fromStdString(e.what())));
    return;
  }
  const std::optional<Eigen::MatrixX3d> truth = document_->groundTruth();
  auto errorMm = [&](const Estimate& e) { return (e.xyzMm - *truth).rowwise().norm().mean(); };
  // The numbers a reader looks for first come first.
  QString text =
      tr("<b>%1-%2</b>").arg(QString::fromStdString(selectorName(options.selector)).toUpper()).arg(options.views);
  if (truth) text += tr(" \u00b7 fused error <b>%1 mm</b>").arg(errorMm(estimate), 0, 'f', 1);
  if (comparison) {
    // (the rank correlation is of the two networks' confidences over all 25 views)
    text += tr("<br>Teacher vs student: %1 of %2 views shared, rank correlation %3")
                .arg(comparison->sharedViews)
                .arg(options.views)
                .arg(comparison->rankCorrelation, 0, 'f', 2);
    if (truth) {
      text += tr(" (errors %1 / %2 mm)")
                  .arg(errorMm(comparison->teacher), 0, 'f', 1)
                  .arg(errorMm(comparison->student), 0, 'f', 1);
    }
  }
  text += tr("<br>Views %1").arg(KeptViews::brief(estimate));
  if (document_->pickedView() >= 0) text += tr("<br>Picked view %1 shown in 3D").arg(document_->pickedView());
  result_->setToolTip(tr("Views %1").arg(KeptViews::each(estimate).join(", ")));
  result_->setText(text);
}

}  // namespace hv::widgets
