// The user guide's text with its pictures fitted to the viewer's width.
#include "GuideBrowser.h"

#include <QImage>
#include <QPixmap>
#include <QScrollBar>
#include <QStyle>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextImageFormat>

#include <algorithm>
#include <utility>
#include <vector>

namespace hv::studio {

GuideBrowser::GuideBrowser(QWidget* parent) : QTextBrowser(parent) {
  connect(this, &QTextBrowser::sourceChanged, this, &GuideBrowser::fitPictures);
}

void GuideBrowser::setSource(const QUrl& name, QTextDocument::ResourceType type) {
  QTextBrowser::setSource(name, type);
  fitPictures();
}

void GuideBrowser::resizeEvent(QResizeEvent* event) {
  QTextBrowser::resizeEvent(event);
  fitPictures();
}

void GuideBrowser::fitPictures() {
  QTextDocument* doc = document();
  // As if the vertical scroll bar were shown: the long guide shows it once its pictures are laid out.
  const int bar = verticalScrollBar()->isVisible() ? 0 : style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  const int room = std::max(80, viewport()->width() - bar - 2 * static_cast<int>(doc->documentMargin()) - 8);
  // Collected first, changed after: a new format may merge or split the fragments being walked.
  std::vector<std::pair<QTextFragment, QTextImageFormat>> changes;
  for (QTextBlock block = doc->begin(); block.isValid(); block = block.next()) {
    for (auto it = block.begin(); !it.atEnd(); ++it) {
      const QTextFragment fragment = it.fragment();
      if (!fragment.isValid() || !fragment.charFormat().isImageFormat()) continue;
      QTextImageFormat image = fragment.charFormat().toImageFormat();
      const QVariant data = doc->resource(QTextDocument::ImageResource, QUrl(image.name()));
      // A file's bytes until the document has drawn them; an image or a pixmap after.
      const QImage picture = data.canConvert<QImage>()    ? data.value<QImage>()
                             : data.canConvert<QPixmap>() ? data.value<QPixmap>().toImage()
                                                          : QImage::fromData(data.toByteArray());
      const QSize natural = picture.isNull() ? QSize() : picture.size();
      if (natural.isEmpty()) continue;
      const int width = std::min(natural.width(), room);
      if (static_cast<int>(image.width()) == width) continue;
      image.setWidth(width);
      image.setHeight(double(natural.height()) * width / natural.width());
      changes.emplace_back(fragment, image);
    }
  }
  for (const auto& [fragment, image] : changes) {
    QTextCursor cursor(doc);
    cursor.setPosition(fragment.position());
    cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
    cursor.setCharFormat(image);
  }
}

}  // namespace hv::studio
