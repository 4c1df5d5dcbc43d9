// Every widget edit becomes one AnnotationDocument change; document changes refresh the widgets.
#include "hv/widgets/AnnotationPanel.h"

#include "hv/core/BoneLengthCheck.h"
#include "hv/core/Error.h"
#include "hv/widgets/AnnotationDocument.h"
#include "hv/widgets/JointNames.h"
#include "hv/widgets/StudioDocument.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace hv::widgets {

namespace {
// The default vocabulary (AnnotationSet::defaultTags), marked for lupdate: files keep the English tag,
// people read it in their language.
[[maybe_unused]] const char* const kDefaultTagNames[] = {
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "occlusion"),
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "missing depth"),
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "wrong crop"),
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "self-contact"),
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "sensor noise"),
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "bad label"),
    QT_TRANSLATE_NOOP("hv::widgets::AnnotationPanel", "object in hand")};
constexpr int kTagRole = Qt::UserRole;  // the tag as stored, whatever the language shown
}  // namespace

QString AnnotationPanel::tagDisplayName(const std::string& tag) {
  return QCoreApplication::translate("hv::widgets::AnnotationPanel", tag.c_str());
}

AnnotationPanel::AnnotationPanel(StudioDocument* studio, QWidget* parent)
    : QWidget(parent), studio_(studio), document_(studio->annotations()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  flag_ = new QCheckBox(tr("Flag this frame"), this);
  flag_->setObjectName("annotationFlag");
  layout->addWidget(flag_);
  tags_ = new QListWidget(this);
  tags_->setObjectName("annotationTags");
  tags_->setMaximumHeight(130);
  layout->addWidget(tags_);
  auto* addRow = new QHBoxLayout;
  newTag_ = new QLineEdit(this);
  newTag_->setObjectName("newTag");
  newTag_->setPlaceholderText(tr("New tag\u2026"));
  auto* add = new QPushButton(tr("Add"), this);
  add->setObjectName("addTag");
  addRow->addWidget(newTag_, 1);
  addRow->addWidget(add);
  layout->addLayout(addRow);
  note_ = new QPlainTextEdit(this);
  note_->setObjectName("annotationNote");
  note_->setPlaceholderText(tr("Note on this frame"));
  note_->setMaximumHeight(70);
  layout->addWidget(note_);

  auto* correction = new QGroupBox(tr("Joint correction"), this);
  auto* c = new QVBoxLayout(correction);
  auto* startRow = new QGridLayout;
  fromFused_ = new QPushButton(tr("From Fused"), correction);
  fromFused_->setObjectName("startFromFused");
  fromTruth_ = new QPushButton(tr("From Truth"), correction);
  fromTruth_->setObjectName("startFromTruth");
  fromPrevious_ = new QPushButton(tr("From Previous"), correction);
  fromPrevious_->setObjectName("startFromPrevious");
  fromPrevious_->setToolTip(tr("Copy the corrected joints of the previous frame"));
  clear_ = new QPushButton(tr("Clear"), correction);
  clear_->setObjectName("clearJoints");
  startRow->addWidget(fromFused_, 0, 0);
  startRow->addWidget(fromTruth_, 0, 1);
  startRow->addWidget(fromPrevious_, 1, 0);
  startRow->addWidget(clear_, 1, 1);
  c->addLayout(startRow);
  auto* form = new QFormLayout;
  dragMode_ = new QComboBox(correction);
  dragMode_->setObjectName("dragMode");
  dragMode_->addItem(tr("keeps its depth in that view"), "depth");
  dragMode_->addItem(tr("snaps to the nearest surface"), "surface");
  form->addRow(tr("A dragged joint"), dragMode_);
  c->addLayout(form);
  joints_ = new QTableWidget(0, 2, correction);
  joints_->setObjectName("jointTable");
  joints_->setHorizontalHeaderLabels({tr("Joint"), tr("Visible")});
  joints_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  joints_->verticalHeader()->setVisible(false);
  joints_->setSelectionBehavior(QAbstractItemView::SelectRows);
  joints_->setSelectionMode(QAbstractItemView::SingleSelection);
  joints_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Eight joints in view at least: the dock scrolls before the table shrinks to a slit.
  joints_->setMinimumHeight(joints_->horizontalHeader()->sizeHint().height() +
                            8 * joints_->verticalHeader()->defaultSectionSize() + 2 * joints_->frameWidth());
  c->addWidget(joints_, 1);
  place_ = new QPushButton(tr("Place Selected Joint in Two Views"), correction);
  place_->setObjectName("placeInTwoViews");
  place_->setCheckable(true);
  place_->setToolTip(tr("Click the joint in one virtual view, then in another: it goes where the two rays meet"));
  c->addWidget(place_);
  layout->addWidget(correction, 1);
  status_ = new QLabel(this);
  status_->setObjectName("annotationStatus");
  status_->setWordWrap(true);
  layout->addWidget(status_);

  connect(document_, &AnnotationDocument::frameChanged, this, [this](int f) {
    if (f < 0 || f == frame_) refresh();
  });
  connect(document_, &AnnotationDocument::tagListChanged, this, &AnnotationPanel::refreshTags);
  connect(flag_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_ || frame_ < 0) return;
    FrameAnnotation a = document_->frame(frame_);
    a.flagged = on;
    document_->change(frame_, a, on ? tr("Flag Frame") : tr("Unflag Frame"));
  });
  connect(tags_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    if (updating_ || frame_ < 0) return;
    FrameAnnotation a = document_->frame(frame_);
    const std::string tag = item->data(kTagRole).toString().toStdString();
    if (item->checkState() == Qt::Checked)
      a.tags.insert(tag);
    else
      a.tags.erase(tag);
    document_->change(frame_, a, tr("Tag \u201c%1\u201d").arg(item->text()));
  });
  connect(add, &QPushButton::clicked, this, &AnnotationPanel::addTag);
  connect(newTag_, &QLineEdit::returnPressed, this, &AnnotationPanel::addTag);
  connect(note_, &QPlainTextEdit::textChanged, this, [this] {
    if (updating_ || frame_ < 0) return;
    FrameAnnotation a = document_->frame(frame_);
    a.note = note_->toPlainText().toStdString();
    document_->change(frame_, a, tr("Edit Note"), QString("note:%1").arg(frame_));  // typing is one undo step
  });
  connect(fromFused_, &QPushButton::clicked, this, [this] { emit startRequested("fused"); });
  connect(fromTruth_, &QPushButton::clicked, this, [this] { emit startRequested("truth"); });
  connect(fromPrevious_, &QPushButton::clicked, this, [this] { emit startRequested("previous"); });
  connect(clear_, &QPushButton::clicked, this, [this] {
    if (frame_ < 0) return;
    FrameAnnotation a = document_->frame(frame_);
    a.jointsXyzMm.reset();
    a.visible.clear();
    a.jointsFrom.clear();
    document_->change(frame_, a, tr("Clear Corrected Joints"));
  });
  connect(joints_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (updating_ || frame_ < 0 || item->column() != 1) return;
    FrameAnnotation a = document_->frame(frame_);
    if (!a.jointsXyzMm) return;
    a.visible[static_cast<size_t>(item->row())] = item->checkState() == Qt::Checked;
    document_->change(frame_, a, tr("Joint Visibility"));
  });
  connect(joints_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (!updating_) emit jointSelected(row);
  });
  connect(place_, &QPushButton::toggled, this, &AnnotationPanel::placingToggled);
  connect(studio_, &StudioDocument::recordingOpened, this, &AnnotationPanel::followDocument);
  connect(studio_, &StudioDocument::frameChanged, this, &AnnotationPanel::followDocument);
  setFrame(-1, layout_);
}

void AnnotationPanel::followDocument() {
  if (!studio_->isOpen() || !document_->isOpen()) {
    setFrame(-1, JointLayout::handView21());
    return;
  }
  // A new recording may bring another layout: the table is rebuilt then, not on every frame.
  const JointLayout& layout = JointLayout::byName(document_->set().jointLayout);
  if (frame_ != studio_->frameIndex() || layout.name != layout_.name)
    setFrame(studio_->frameIndex(), layout);
  else
    refresh();
}

QString AnnotationPanel::boneWarnings() const {
  if (frame_ < 0 || !document_->frame(frame_).jointsXyzMm) return {};
  const DepthFrame& frame = studio_->frame();
  std::optional<Eigen::MatrixX3d> truth;
  if (frame.groundTruthXyzMm && frame.layoutName == layout_.name) truth = frame.groundTruthXyzMm;
  const BoneLengthCheck check(layout_, truth);
  QStringList odd;
  for (const BoneLengthDeviation& d : check.deviations(*document_->frame(frame_).jointsXyzMm)) {
    const auto [i, j] = layout_.bones[static_cast<size_t>(d.bone)];
    odd << tr("%1\u2013%2 %3 mm (%4)")
               .arg(JointNames::display(layout_.jointNames[static_cast<size_t>(i)]),
                    JointNames::display(layout_.jointNames[static_cast<size_t>(j)]))
               .arg(d.lengthMm, 0, 'f', 0)
               .arg(d.referenceMm, 0, 'f', 0);
  }
  if (odd.isEmpty()) return {};
  const QString against = check.reference() == BoneLengthCheck::Reference::GroundTruth ? tr("this frame's ground truth")
                                                                                       : tr("a typical adult hand");
  return tr("<b>Bone lengths off by more than 25 %</b> from %1: %2").arg(against, odd.join(", "));
}

void AnnotationPanel::addTag() {
  const QString tag = newTag_->text().trimmed();
  if (tag.isEmpty() || !document_->isOpen()) return;
  std::vector<std::string> tags = document_->set().tagList;
  if (std::find(tags.begin(), tags.end(), tag.toStdString()) == tags.end()) {
    tags.push_back(tag.toStdString());
    document_->setTagList(tags);
  }
  newTag_->clear();
}

void AnnotationPanel::setFrame(int frame, const JointLayout& layout) {
  frame_ = frame;
  layout_ = layout;
  refreshTags();
  refresh();
}

void AnnotationPanel::refreshTags() {
  updating_ = true;
  tags_->clear();
  const FrameAnnotation& a = frame_ >= 0 ? document_->frame(frame_) : FrameAnnotation();
  std::vector<std::string> shown = document_->set().tagList;
  for (const std::string& t : a.tags) {  // a tag of the frame that left the vocabulary still shows
    if (std::find(shown.begin(), shown.end(), t) == shown.end()) shown.push_back(t);
  }
  for (const std::string& t : shown) {
    auto* item = new QListWidgetItem(tagDisplayName(t), tags_);
    item->setData(kTagRole, QString::fromStdString(t));
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(a.tags.count(t) ? Qt::Checked : Qt::Unchecked);
  }
  updating_ = false;
}

void AnnotationPanel::refresh() {
  const bool open = frame_ >= 0 && document_->isOpen();
  setEnabled(open);
  updating_ = true;
  const FrameAnnotation none;
  const FrameAnnotation& a = open ? document_->frame(frame_) : none;
  flag_->setChecked(a.flagged);
  if (note_->toPlainText().toStdString() != a.note) note_->setPlainText(QString::fromStdString(a.note));
  for (int i = 0; i < tags_->count(); ++i) {
    QListWidgetItem* item = tags_->item(i);
    item->setCheckState(a.tags.count(item->data(kTagRole).toString().toStdString()) ? Qt::Checked : Qt::Unchecked);
  }
  const int selected = joints_->currentRow();
  joints_->setRowCount(layout_.jointCount());
  for (int j = 0; j < layout_.jointCount(); ++j) {
    auto* name = new QTableWidgetItem(JointNames::display(layout_.jointNames[static_cast<size_t>(j)]));
    joints_->setItem(j, 0, name);
    auto* visible = new QTableWidgetItem;
    visible->setFlags(a.jointsXyzMm ? Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable
                                    : Qt::ItemIsSelectable);
    visible->setCheckState(!a.jointsXyzMm || a.visible[static_cast<size_t>(j)] ? Qt::Checked : Qt::Unchecked);
    joints_->setItem(j, 1, visible);
  }
  if (selected >= 0 && selected < layout_.jointCount()) joints_->setCurrentCell(selected, 0);
  clear_->setEnabled(a.jointsXyzMm.has_value());
  place_->setEnabled(open);
  updating_ = false;
  if (!placing()) setStatus(boneWarnings());
}

int AnnotationPanel::selectedJoint() const { return joints_->currentRow(); }

void AnnotationPanel::selectJoint(int joint) {
  updating_ = true;
  joints_->setCurrentCell(joint, 0);
  updating_ = false;
}

bool AnnotationPanel::snapToSurface() const { return dragMode_->currentData().toString() == "surface"; }

bool AnnotationPanel::placing() const { return place_->isChecked(); }

void AnnotationPanel::setPlacing(bool on) { place_->setChecked(on); }

void AnnotationPanel::setStatus(const QString& text) { status_->setText(text); }

}  // namespace hv::widgets
