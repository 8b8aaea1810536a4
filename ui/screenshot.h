#pragma once

#include <QObject>
#include <QString>

namespace hil::ui {

class MainWindow;

// `hilbench --screenshot FILE.png [--run-for S]`: starts the loaded config, lets it run for S
// simulated seconds (the config's duration if not given), renders the whole window into the
// PNG and quits the event loop with 0; 1 if the PNG could not be written or the run did not
// start (the PNG then shows the window saying why).
class Screenshot : public QObject {
    Q_OBJECT
  public:
    Screenshot(MainWindow& window, QString path, double run_for_s);
    void begin();  // after the window is shown

  private:
    void finish();

    MainWindow& window_;
    QString path_;
    double run_for_s_;
    bool done_ = false;
    bool started_ = true;
};

}  // namespace hil::ui
