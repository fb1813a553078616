// main() of the display-layer tests: GoogleTest with a QApplication (the view tests show a
// SpineView), the views' default OpenGL surface format set first.
#include "widgets/gl_check.h"

#include <QApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    spine::widgets::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
