#pragma once
// UnmatchedLayersPanel — after a layered import, the layers whose names matched no region or state (docs/
// layered-art.md's convention), as thumbnails an artist drags onto a state slot. Before, they were only named in
// the Log dock (hidden by default) and could not be dragged from anywhere. Each layer is written, on the file's
// canvas, to a PNG in a folder of the panel's own, and dragged as that file: a state slot takes it as it takes
// any canvas-sized art (cropped to the region), and the sample's provenance names the layer.
#include "core/art/LayerMapping.h"
#include "core/art/LayeredImage.h"

#include <QListWidget>
#include <QTemporaryDir>
#include <QWidget>

class QLabel;

namespace coart::ui {

class UnmatchedLayersPanel : public QWidget {
    Q_OBJECT
public:
    explicit UnmatchedLayersPanel(QWidget* parent = nullptr);

    /// Shows the unmatched layers of `art` (replacing what the panel showed). Returns how many it shows; a layer
    /// that cannot be written out is listed with its reason and no drag.
    int showLayers(const LayeredImage& art, const std::vector<UnmatchedLayer>& unmatched);
    void clear();
    QListWidget* list() const { return list_; }

private:
    QLabel* title_;
    QListWidget* list_;
    QTemporaryDir files_;
};

} // namespace coart::ui
