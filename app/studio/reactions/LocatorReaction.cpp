// Choosing what centres the crops.
#include "reactions/LocatorReaction.h"

#include "StatusReporter.h"
#include "hv/core/Error.h"
#include "hv/widgets/StudioDocument.h"
#include "reactions/DialogFolder.h"

#include <QAction>
#include <QActionGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>

namespace hv::studio {

LocatorReaction::LocatorReaction(QMenu* menu, widgets::StudioDocument* document, StatusReporter* reporter)
    : QObject(menu), document_(document), reporter_(reporter), group_(new QActionGroup(menu)) {
  menu->setObjectName("locatorMenu");
  truth_ = menu->addAction(tr("&Ground Truth Where Labelled"));
  truth_->setObjectName("locatorTruth");
  truth_->setToolTip(
      tr("The official rule: the crop centred on the labelled joints; frames without labels are "
         "found automatically"));
  automatic_ = menu->addAction(tr("&Automatic (No Labels)"));
  automatic_->setObjectName("locatorAutomatic");
  automatic_->setToolTip(
      tr("The hand found from depth alone and followed from frame to frame, as on a "
         "recording of your own; click the hand in the scene to put it right"));
  file_ = menu->addAction(tr("Centres from a &File\u2026"));
  file_->setObjectName("locatorFile");
  file_->setToolTip(tr("A centre per frame, one line each (x y z in mm, or invalid), as V2V-PoseNet published them"));
  for (QAction* a : {truth_, automatic_, file_}) {
    a->setCheckable(true);
    group_->addAction(a);
  }
  showChosen();
  // A recording the chosen locator cannot centre (a centre file of another length) sets it back.
  connect(document_, &widgets::StudioDocument::recordingOpened, this, &LocatorReaction::showChosen);
  connect(truth_, &QAction::triggered, this, [this] { choose("default"); });
  connect(automatic_, &QAction::triggered, this, [this] { choose("auto"); });
  connect(file_, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(reporter_->window(), tr("Hand Centres"), DialogFolder::start("centres", document_),
                                     tr("Centre files (*.txt);;All files (*)"));
    if (path.isEmpty()) {
      showChosen();
      return;
    }
    DialogFolder::remember("centres", path);
    choose("file:" + path);
  });
}

bool LocatorReaction::choose(const QString& name) {
  try {
    document_->setLocator(name.toStdString());
  } catch (const Error& e) {
    reporter_->error(QString::fromStdString(e.what()));
    showChosen();
    return false;
  }
  showChosen();
  QString chosen = group_->checkedAction() ? group_->checkedAction()->text().remove('&') : name;
  reporter_->status(tr("Crops centred by: %1").arg(chosen.remove(QStringLiteral("\u2026"))));
  return true;
}

void LocatorReaction::showChosen() {
  switch (document_->analyzerOptions().locator) {
    case LocatorMode::Automatic:
      automatic_->setChecked(true);
      file_->setText(tr("Centres from a &File\u2026"));
      break;
    case LocatorMode::File:
      file_->setChecked(true);
      file_->setText(tr("Centres from a &File (%1)\u2026")
                         .arg(QFileInfo(QString::fromStdString(document_->analyzerOptions().centreFile)).fileName()));
      break;
    default:
      truth_->setChecked(true);
      file_->setText(tr("Centres from a &File\u2026"));
      break;
  }
}

}  // namespace hv::studio
