#pragma once

#include <QScrollArea>

namespace hil::ui {

// A dock's content in a vertical scroll area: on a small screen the dock gets shorter than its
// panel and scrolls instead of clipping it or forcing the window taller; its width stays that of
// the panel (never a horizontal scroll bar that hides half a button).
class DockScroll : public QScrollArea {
    Q_OBJECT
  public:
    explicit DockScroll(QWidget* content, QWidget* parent = nullptr);

    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;
};

}  // namespace hil::ui
