#include "ui/UnmatchedLayersPanel.h"

#include "core/io/ImageFile.h"
#include "ui/Counted.h"
#include "ui/ImageConvert.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QMimeData>
#include <QUrl>
#include <QVBoxLayout>


#include <algorithm>

namespace coart::ui {

namespace {

constexpr int kFileRole = Qt::UserRole + 1;

/// A list whose items drag as the files they stand for (file URLs), which every state slot accepts.
class LayerList : public QListWidget {
public:
    using QListWidget::QListWidget;

protected:
    QStringList mimeTypes() const override { return {"text/uri-list"}; }
    QMimeData* mimeData(const QList<QListWidgetItem*>& items) const override
    {
        QList<QUrl> urls;
        for (const QListWidgetItem* item : items)
            if (const QString f = item->data(kFileRole).toString(); !f.isEmpty())
                urls << QUrl::fromLocalFile(f);
        if (urls.isEmpty())
            return nullptr;
        auto* mime = new QMimeData;
        mime->setUrls(urls);
        return mime;
    }
};

/// "mouth-left/extra 2" → "mouth-left - extra 2": a file name that still says which layer it was.
QString fileNameFor(const std::string& layer)
{
    QString name = QString::fromStdString(layer);
    name.replace('/', " - ");
    for (QChar& ch : name)
        if (ch.unicode() < 32 || ch == '\\' || ch == ':')
            ch = '_';
    return name.left(120) + ".png";
}

} // namespace

UnmatchedLayersPanel::UnmatchedLayersPanel(QWidget* parent)
    : QWidget(parent), title_(new QLabel(this)), list_(new LayerList(this))
{
    setObjectName("unmatchedLayers");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    title_->setWordWrap(true);
    layout->addWidget(title_);
    list_->setObjectName("unmatchedLayerList");
    list_->setViewMode(QListView::IconMode);
    list_->setIconSize({96, 96});
    list_->setGridSize({120, 130});
    list_->setResizeMode(QListView::Adjust);
    list_->setMovement(QListView::Static);
    list_->setWordWrap(true);
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    list_->setDragEnabled(true);
    list_->setDragDropMode(QAbstractItemView::DragOnly);
    list_->setDefaultDropAction(Qt::CopyAction);
    layout->addWidget(list_, 1);
    clear();
}

void UnmatchedLayersPanel::clear()
{
    list_->clear();
    title_->setText(tr("Layers of an imported file that matched no region or state show here."));
}

int UnmatchedLayersPanel::showLayers(const LayeredImage& art, const std::vector<UnmatchedLayer>& unmatched)
{
    list_->clear();
    const QString source = QFileInfo(QString::fromStdString(art.file)).fileName();
    const QDir folder(files_.path() + "/" + QString::number(QDateTime::currentMSecsSinceEpoch()));
    folder.mkpath(".");
    for (const UnmatchedLayer& u : unmatched) {
        auto* item = new QListWidgetItem(QString::fromStdString(u.layer), list_);
        item->setToolTip(tr("%1, layer \"%2\": %3 — drag it onto a state slot")
                             .arg(source, QString::fromStdString(u.layer), QString::fromStdString(u.reason)));
        const auto layer = std::find_if(art.layers.begin(), art.layers.end(),
                                        [&](const Layer& l) { return l.path() == u.layer; });
        if (layer == art.layers.end() || layer->image.empty())
            continue;
        const QString file = folder.filePath(fileNameFor(u.layer));
        if (!files_.isValid() || !writeImage(file.toStdString(), layerOnCanvas(*layer, art.canvas))) {
            item->setToolTip(item->toolTip() + tr(" (it could not be written out to drag: %1)").arg(file));
            continue;
        }
        item->setData(kFileRole, file);
        item->setIcon(QIcon(QPixmap::fromImage(toQImage(layer->image))));
    }
    title_->setText(counted(static_cast<qint64>(unmatched.size()),
                            tr("<b>%1 unmatched layer</b> of %2 — drag it onto a state slot to use it"),
                            tr("<b>%1 unmatched layers</b> of %2 — drag one onto a state slot to use it"))
                        .arg(source));
    return static_cast<int>(unmatched.size());
}

} // namespace coart::ui
