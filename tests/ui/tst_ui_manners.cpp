// Desktop manners of a window that drives a running loop: a wheel turned over a field the user
// did not focus changes nothing (the page scrolls instead), a wheel on a focused gain reaches the
// running loop only when committed (Enter), and an edited config is never replaced or closed
// without asking Save / Discard / Cancel.
#include <QAbstractSlider>
#include <QComboBox>
#include <QLabel>
#include <QMenu>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QWheelEvent>

#include "ui/controller_panel.h"
#include "ui/plot_panel.h"
#include "ui_test_support.h"

using hil::ControllerKind;
using hil::ui::ExactSpinBox;
using hil::ui::MainWindow;
using State = hil::ui::RunBridge::State;
using namespace ui_test;

namespace {

QString write_text(const QString& path, const QByteArray& text) {
    QFile file(path);
    if (file.open(QIODevice::WriteOnly)) file.write(text);
    return path;
}

// One notch of the wheel (120 eighths of a degree, away from the user) over the middle of `w`,
// as the window system delivers it.
void wheel(QWidget* w) {
    const QPointF local(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent e(local, w->mapToGlobal(local), QPoint(), QPoint(0, 120), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

QAction* preset_action(MainWindow& w, const QString& name) {
    for (QMenu* menu : w.findChildren<QMenu*>()) {
        if (menu->title() != "&Presets") continue;
        for (QAction* a : menu->actions())
            if (a->text() == name) return a;
    }
    return nullptr;
}

// A continuous paced run, going.
bool start_continuous(MainWindow& w) {
    w.run_panel()->set_mode({true, true});
    QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
    return QTest::qWaitFor([&] { return w.run().last_time_s() > 0.2; }, 10000);
}

}  // namespace

class TestUiManners : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void every_field_takes_focus_only_by_click_or_tab() {
        MainWindow w(false);
        w.show();
        int fields = 0;
        for (QWidget* field : w.findChildren<QWidget*>()) {
            const bool slider =
                qobject_cast<QAbstractSlider*>(field) && !qobject_cast<QScrollBar*>(field);
            if (!qobject_cast<QAbstractSpinBox*>(field) && !qobject_cast<QComboBox*>(field) &&
                !slider)
                continue;
            if (!field->isVisible()) continue;
            ++fields;
            QVERIFY2(field->focusPolicy() == Qt::StrongFocus,
                     qPrintable(QString("%1 %2").arg(field->metaObject()->className(),
                                                     field->objectName())));
        }
        QVERIFY2(fields > 30, qPrintable(QString::number(fields)));
    }

    void a_wheel_over_an_unfocused_field_leaves_the_running_loop_alone() {
        MainWindow w(false);
        w.show();
        QVERIFY(start_continuous(w));
        ExactSpinBox* k3 = w.controller()->gain(ControllerKind::Backstepping, "k_3");
        QComboBox* controller = w.controller()->kind();
        QVERIFY(!k3->hasFocus() && !controller->hasFocus());
        const double k3_before = k3->value();
        const int controller_before = controller->currentIndex();
        QSignalSpy edited(k3, &ExactSpinBox::edited);
        wheel(k3);
        wheel(k3->findChild<QLineEdit*>());  // over the text itself
        wheel(controller);
        QTest::qWait(300);  // a live change would be marked on the plots within a few ticks
        QCOMPARE(k3->value(), k3_before);
        QCOMPARE(edited.count(), 0);
        QCOMPARE(controller->currentIndex(), controller_before);
        QVERIFY(!k3->hasFocus());  // the wheel gave it no focus either
        QCOMPARE(w.plots()->change_marks_s().size(), 0);
        QCOMPARE(w.run().state(), State::Running);
        w.stop_run();
    }

    void a_wheel_on_a_focused_gain_is_sent_on_enter_not_per_notch() {
        MainWindow w(false);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QVERIFY(start_continuous(w));
        ExactSpinBox* k3 = w.controller()->gain(ControllerKind::Backstepping, "k_3");
        k3->setFocus(Qt::MouseFocusReason);
        QTRY_VERIFY(k3->hasFocus());
        const double before = k3->value();
        QSignalSpy edited(k3, &ExactSpinBox::edited);
        wheel(k3);
        wheel(k3);
        QCOMPARE(k3->value(), before + 2 * k3->singleStep());  // the field moves with the wheel
        QTest::qWait(300);
        QCOMPARE(edited.count(), 0);  // ... the loop does not
        QCOMPARE(w.plots()->change_marks_s().size(), 0);
        QTest::keyClick(k3, Qt::Key_Return);
        QCOMPARE(edited.count(), 1);
        QTRY_COMPARE_WITH_TIMEOUT(w.plots()->change_marks_s().size(), 1, 5000);
        w.stop_run();
    }

    void an_edited_config_is_not_replaced_or_closed_without_asking() {
        const QString path = dir_.filePath("mine.json");
        {
            MainWindow source(false);
            QString error;
            QVERIFY2(source.save_config_to(path, &error), qPrintable(error));
        }
        MainWindow w(false);
        w.set_asks_before_discarding(true);
        w.show();
        QString error;
        QVERIFY2(w.open_config(path, &error), qPrintable(error));
        ExactSpinBox* k3 = w.controller()->gain(ControllerKind::Backstepping, "k_3");
        type_into(k3, "123");
        QVERIFY(w.unsaved());
        QAction* pid = preset_action(w, "paper_pid");
        QVERIFY(pid);

        QString asked;
        answer_next_dialog("Cancel", &asked);
        pid->trigger();
        QVERIFY2(asked.contains("mine.json has changes that are not saved"), qPrintable(asked));
        QCOMPARE(k3->value(), 123.0);  // kept, still unsaved
        QVERIFY(w.unsaved());

        answer_next_dialog("Cancel");
        QVERIFY(!w.close());  // Ctrl+Q while idle asks too
        QVERIFY(w.isVisible());

        answer_next_dialog("Save");
        QVERIFY(w.close());
        QString saved = QString::fromUtf8(file_bytes(path));
        QVERIFY2(saved.contains("\"k_3\": 123"), qPrintable(saved));

        MainWindow again(false);
        again.set_asks_before_discarding(true);
        again.show();
        QVERIFY(again.open_config(path, &error));
        type_into(again.controller()->gain(ControllerKind::Backstepping, "k_3"), "124");
        answer_next_dialog("Discard");
        preset_action(again, "paper_pid")->trigger();
        QCOMPARE(again.controller()->kind()->currentText(), QString("PID"));
        QVERIFY(!again.unsaved());
        QVERIFY(again.close());  // nothing unsaved: no question
    }

    // A banner belongs to its action: the action's later success takes it down, another
    // action's banner stays, and the status bar tells the latest.
    void a_banner_goes_when_its_action_later_succeeds() {
        MainWindow w(false);
        w.show();
        QLabel* banner = w.banner();
        // Overlay: a CSV that is not a run's, then one that is.
        const QString bad = write_text(dir_.filePath("not_a_run.csv"), "a,b\n1,2\n");
        const QString good = write_text(dir_.filePath("a_run.csv"),
                                        "t_s,theta_deg,theta_ref_deg\n0,0,0\n0.001,0.1,0.2\n");
        w.overlay_csv_file(bad);
        QVERIFY(banner->isVisible() && banner->text().contains("no column t_s"));
        w.overlay_csv_file(good);
        QVERIFY2(!banner->isVisible(), qPrintable(banner->text()));
        QVERIFY(w.statusBar()->currentMessage().contains("Overlaid"));
        // A field: a refused value, then a value taken.
        ExactSpinBox* k4 = w.controller()->gain(ControllerKind::Backstepping, "k_4");
        type_into(k4, "-5");
        QVERIFY(banner->isVisible() && banner->text().startsWith("Refused"));
        type_into(k4, "390");
        QVERIFY2(!banner->isVisible(), qPrintable(banner->text()));
        QVERIFY2(!w.statusBar()->currentMessage().startsWith("Refused"),
                 qPrintable(w.statusBar()->currentMessage()));
        // Another action's banner is not the field's to take down.
        QAction* export_csv = nullptr;  // File ▸ Export run CSV…, as the user picks it
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == "Export run &CSV…") export_csv = a;
        QVERIFY(export_csv);
        export_csv->trigger();  // nothing recorded yet: said before any dialog opens
        QVERIFY(banner->isVisible() && banner->text().startsWith("Nothing to export"));
        type_into(k4, "391");
        QVERIFY(banner->isVisible() && banner->text().startsWith("Nothing to export"));
    }

    // The status bar tells the state the loop is in now: not "running in real time" while
    // paused (it did).
    void the_status_bar_says_paused_while_paused() {
        MainWindow w(false);
        w.show();
        QVERIFY(start_continuous(w));
        QVERIFY(w.statusBar()->currentMessage().startsWith("running"));
        QTest::mouseClick(w.run_panel()->pause_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().state() == State::Paused; }, 5000));
        QVERIFY2(w.statusBar()->currentMessage().startsWith("paused at t = "),
                 qPrintable(w.statusBar()->currentMessage()));
        QTest::mouseClick(w.run_panel()->resume_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().state() == State::Running; }, 5000));
        QVERIFY2(w.statusBar()->currentMessage().startsWith("running"),
                 qPrintable(w.statusBar()->currentMessage()));
        w.stop_run();
        QVERIFY(QTest::qWaitFor([&] { return !w.run().active(); }, 10000));
    }
};

QTEST_MAIN(TestUiManners)
#include "tst_ui_manners.moc"
