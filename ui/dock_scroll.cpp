#include "ui/dock_scroll.h"

#include <QScrollBar>
#include <algorithm>

namespace hil::ui {

namespace {
constexpr int kMinHeightPx = 80;  // a title's worth of the panel is always shown
}

DockScroll::DockScroll(QWidget* content, QWidget* parent) : QScrollArea(parent) {
    setFrameShape(QFrame::NoFrame);
    setWidgetResizable(true);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setWidget(content);
}

QSize DockScroll::minimumSizeHint() const {
    const int bar = verticalScrollBar()->sizeHint().width();
    const QSize content = widget() ? widget()->minimumSizeHint() : QSize();
    return {content.width() + bar, std::min(kMinHeightPx, content.height())};
}

QSize DockScroll::sizeHint() const {
    const int bar = verticalScrollBar()->sizeHint().width();
    const QSize content = widget() ? widget()->sizeHint() : QSize();
    return {content.width() + bar, content.height()};
}

}  // namespace hil::ui
