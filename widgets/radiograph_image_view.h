// A zoomable, pannable view of one radiograph with the user's marks drawn over it.
#pragma once

#include "engine/io/radiograph_image.h"
#include "engine/io/radiograph_marks.h"

#include <QColor>
#include <QGraphicsView>
#include <QImage>
#include <QPointF>
#include <QString>
#include <QVector>

#include <optional>

class QGraphicsPixmapItem;
class QGraphicsItemGroup;

namespace spine::widgets {

/// Shows a GrayImage (windowed to its 0.5-99.5 % grey levels) in image-pixel scene coordinates:
/// scene point (x, y) is the image position (column x, row y), pixel centres at integers.
/// Wheel zooms about the cursor, middle or right drag pans (left drag too when clicks are not
/// wanted), double-click fits the image. Left clicks are reported in image pixels.
class RadiographImageView : public QGraphicsView {
    Q_OBJECT
public:
    explicit RadiographImageView(QWidget* parent = nullptr);

    void setImage(const engine::GrayImage& image);
    void clearImage();
    bool hasImage() const { return m_width > 0; }
    /// The 8-bit picture shown (for tests and screenshots).
    const QImage& picture() const { return m_picture; }

    /// When true, left clicks are reported (imageClicked / clickedOutside) instead of panning.
    void setClicksWanted(bool wanted);
    bool clicksWanted() const { return m_clicksWanted; }

    /// Fits the whole image into the view.
    void fitImage();
    /// Zooms by `factor` about the view centre.
    void zoomBy(double factor);
    double zoom() const;
    /// Centres the view on an image position at a given zoom (screen pixels per image pixel).
    void showAt(const QPointF& imagePx, double zoom);

    /// Widget (viewport) position of an image position: for tests that click.
    QPoint viewportPointOf(const QPointF& imagePx) const;

    /// What is drawn over the image. Coordinates in image pixels.
    struct Overlay {
        struct Line {
            QPointF p0, p1;
            QColor colour;
            QString label; ///< drawn beside the line's end (empty: none)
            bool dashed = false;
        };
        struct Polygon {
            QVector<QPointF> points;
            QColor colour;
        };
        QVector<Line> lines;
        QVector<Polygon> polygons;
        QVector<QPointF> pending; ///< clicks waiting for their second point
        QColor pendingColour = QColor(255, 200, 0);
    };
    void setOverlay(const Overlay& overlay);

signals:
    void imageClicked(const QPointF& imagePx);
    /// A click that missed the image (outside its rectangle).
    void clickedOutside(const QPointF& scenePos);

protected:
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    QGraphicsScene* m_scene = nullptr;
    QGraphicsPixmapItem* m_pixmapItem = nullptr;
    QGraphicsItemGroup* m_overlayGroup = nullptr;
    QImage m_picture;
    int m_width = 0;
    int m_height = 0;
    bool m_clicksWanted = false;
    bool m_panning = false;
    bool m_fitted = true; ///< refit on resize until the user zooms
    QPoint m_lastPan;
    QPoint m_pressPos;
};

} // namespace spine::widgets
