#pragma once

#include <QObject>
#include <QString>

namespace hil::ui {

class MainWindow;

// `hilbench --screenshot FILE.png [--run-for S] [--view T0:T1]`: starts the loaded config, lets
// it run for S simulated seconds (the config's duration if not given), shows the plots' time
// range [T0, T1] if given (values autoscaled to it), renders the whole window into the PNG and
// quits the event loop with 0; 1 if the PNG could not be written or the run did not start (the PNG
// then shows the window saying why).
class Screenshot : public QObject {
    Q_OBJECT
  public:
    struct View {
        double lower_s = 0.0, upper_s = 0.0;  // upper <= lower: the plots as the run left them
    };
    Screenshot(MainWindow& window, QString path, double run_for_s, View view);
    void begin();  // after the window is shown

  private:
    void finish();

    MainWindow& window_;
    QString path_;
    double run_for_s_;
    View view_;
    bool done_ = false;
    bool started_ = true;
};

}  // namespace hil::ui
