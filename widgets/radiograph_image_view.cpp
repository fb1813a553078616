#include "widgets/radiograph_image_view.h"

#include <QGraphicsItemGroup>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QMouseEvent>
#include <QPainterPath>
#include <QPen>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <vector>

namespace spine::widgets {

namespace {

/// 8-bit picture of a radiograph, windowed to its 0.5-99.5 % grey levels.
QImage toPicture(const engine::GrayImage& image) {
    QImage out(image.width, image.height, QImage::Format_Grayscale8);
    if (image.empty())
        return out;
    std::vector<float> sorted;
    const std::size_t n = image.pixels.size();
    const std::size_t step = std::max<std::size_t>(1, n / 200000);
    for (std::size_t i = 0; i < n; i += step)
        sorted.push_back(image.pixels[i]);
    std::sort(sorted.begin(), sorted.end());
    const float lo = sorted[sorted.size() / 200];
    const float hi = sorted[sorted.size() - 1 - sorted.size() / 200];
    const float scale = hi > lo ? 255.0f / (hi - lo) : 1.0f;
    for (int y = 0; y < image.height; ++y) {
        uchar* row = out.scanLine(y);
        for (int x = 0; x < image.width; ++x)
            row[x] = static_cast<uchar>(std::clamp((image.at(x, y) - lo) * scale, 0.0f, 255.0f));
    }
    return out;
}

} // namespace

RadiographImageView::RadiographImageView(QWidget* parent)
    : QGraphicsView(parent), m_scene(new QGraphicsScene(this)) {
    setScene(m_scene);
    setBackgroundBrush(QColor(24, 26, 30));
    setRenderHints(QPainter::Antialiasing | QPainter::SmoothPixmapTransform);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setMinimumSize(200, 260);
    m_pixmapItem = m_scene->addPixmap(QPixmap());
    m_pixmapItem->setOffset(-0.5, -0.5);
    m_pixmapItem->setTransformationMode(Qt::SmoothTransformation);
    m_overlayGroup = new QGraphicsItemGroup;
    m_scene->addItem(m_overlayGroup);
}

void RadiographImageView::setImage(const engine::GrayImage& image) {
    m_picture = toPicture(image);
    m_width = image.width;
    m_height = image.height;
    m_pixmapItem->setPixmap(QPixmap::fromImage(m_picture));
    m_scene->setSceneRect(QRectF(-0.5, -0.5, m_width, m_height).adjusted(-40, -40, 40, 40));
    setOverlay({});
    fitImage();
}

void RadiographImageView::clearImage() {
    m_picture = QImage();
    m_width = m_height = 0;
    m_pixmapItem->setPixmap(QPixmap());
    setOverlay({});
}

void RadiographImageView::setClicksWanted(bool wanted) {
    m_clicksWanted = wanted;
    setDragMode(wanted ? QGraphicsView::NoDrag : QGraphicsView::ScrollHandDrag);
    viewport()->setCursor(wanted ? Qt::CrossCursor : Qt::OpenHandCursor);
}

void RadiographImageView::fitImage() {
    if (m_width <= 0)
        return;
    fitInView(QRectF(-0.5, -0.5, m_width, m_height).adjusted(-8, -8, 8, 8), Qt::KeepAspectRatio);
    m_fitted = true;
}

void RadiographImageView::zoomBy(double factor) {
    const double z = zoom() * factor;
    if (z < 0.02 || z > 40)
        return;
    const ViewportAnchor anchor = transformationAnchor();
    setTransformationAnchor(QGraphicsView::AnchorViewCenter);
    scale(factor, factor);
    setTransformationAnchor(anchor);
    m_fitted = false;
}

double RadiographImageView::zoom() const {
    return transform().m11();
}

void RadiographImageView::showAt(const QPointF& imagePx, double z) {
    resetTransform();
    scale(z, z);
    centerOn(imagePx);
    m_fitted = false;
}

QPoint RadiographImageView::viewportPointOf(const QPointF& imagePx) const {
    return mapFromScene(imagePx);
}

void RadiographImageView::setOverlay(const Overlay& overlay) {
    for (QGraphicsItem* item : m_overlayGroup->childItems()) {
        m_overlayGroup->removeFromGroup(item);
        delete item;
    }
    auto cosmetic = [](const QColor& c, double width, bool dashed) {
        QPen pen(c, width);
        pen.setCosmetic(true);
        if (dashed)
            pen.setStyle(Qt::DashLine);
        return pen;
    };
    for (const auto& p : overlay.polygons) {
        auto* item = new QGraphicsPolygonItem(QPolygonF(p.points));
        QColor fill = p.colour;
        fill.setAlpha(40);
        item->setBrush(fill);
        item->setPen(cosmetic(p.colour, 1.5, true));
        m_overlayGroup->addToGroup(item);
    }
    for (const auto& l : overlay.lines) {
        auto* item = new QGraphicsLineItem(QLineF(l.p0, l.p1));
        item->setPen(cosmetic(l.colour, 2.0, l.dashed));
        m_overlayGroup->addToGroup(item);
        for (const QPointF& c : {l.p0, l.p1}) {
            auto* dot = new QGraphicsEllipseItem(-3, -3, 6, 6);
            dot->setPos(c);
            dot->setFlag(QGraphicsItem::ItemIgnoresTransformations);
            dot->setPen(cosmetic(l.colour, 1.0, false));
            dot->setBrush(l.colour);
            m_overlayGroup->addToGroup(dot);
        }
        if (!l.label.isEmpty()) {
            auto* text = new QGraphicsSimpleTextItem(l.label);
            text->setBrush(l.colour);
            QFont f = text->font();
            f.setBold(true);
            text->setFont(f);
            text->setFlag(QGraphicsItem::ItemIgnoresTransformations);
            const QPointF right = l.p0.x() > l.p1.x() ? l.p0 : l.p1;
            text->setPos(right + QPointF(4, -8 / std::max(zoom(), 0.05)));
            m_overlayGroup->addToGroup(text);
        }
    }
    for (const QPointF& p : overlay.pending) {
        QPainterPath cross;
        cross.moveTo(-9, 0);
        cross.lineTo(9, 0);
        cross.moveTo(0, -9);
        cross.lineTo(0, 9);
        auto* item = new QGraphicsPathItem(cross);
        item->setPen(cosmetic(overlay.pendingColour, 2.0, false));
        item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        item->setPos(p);
        m_overlayGroup->addToGroup(item);
    }
}

void RadiographImageView::wheelEvent(QWheelEvent* event) {
    if (m_width <= 0)
        return;
    const double steps = event->angleDelta().y() / 120.0;
    const double factor = std::pow(1.25, steps);
    const double z = zoom() * factor;
    if (z < 0.02 || z > 40)
        return;
    scale(factor, factor); // about the cursor (AnchorUnderMouse)
    m_fitted = false;
    event->accept();
}

void RadiographImageView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton) {
        m_panning = true;
        m_lastPan = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    m_pressPos = event->position().toPoint();
    if (m_clicksWanted && event->button() == Qt::LeftButton) {
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void RadiographImageView::mouseMoveEvent(QMouseEvent* event) {
    if (m_panning) {
        const QPoint p = event->position().toPoint();
        const QPoint d = p - m_lastPan;
        m_lastPan = p;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        m_fitted = false;
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void RadiographImageView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_panning && (event->button() == Qt::MiddleButton || event->button() == Qt::RightButton)) {
        m_panning = false;
        viewport()->setCursor(m_clicksWanted ? Qt::CrossCursor : Qt::OpenHandCursor);
        event->accept();
        return;
    }
    if (m_clicksWanted && event->button() == Qt::LeftButton && m_width > 0) {
        const QPointF scenePos = mapToScene(event->position().toPoint());
        const QRectF imageRect(-0.5, -0.5, m_width, m_height);
        if (imageRect.contains(scenePos))
            emit imageClicked(scenePos);
        else
            emit clickedOutside(scenePos);
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void RadiographImageView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (!m_clicksWanted) {
        fitImage();
        event->accept();
        return;
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void RadiographImageView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    if (m_fitted)
        fitImage();
}

} // namespace spine::widgets
