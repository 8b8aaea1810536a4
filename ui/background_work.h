#pragma once

#include <QDialog>
#include <QDialogButtonBox>
#include <QPushButton>
#include <atomic>
#include <functional>
#include <thread>

namespace hil::ui {

// The worker thread of a dialog that computes in the background (Tune, Identify): one job at
// a time, never on the GUI or RT thread, with a cancel flag the job polls. A dialog declares it
// after everything the job reads: it is destroyed first, and its destructor cancels the job and
// waits for it.
class BackgroundWork {
  public:
    BackgroundWork() = default;
    BackgroundWork(const BackgroundWork&) = delete;
    BackgroundWork& operator=(const BackgroundWork&) = delete;
    ~BackgroundWork() {
        cancel_ = true;
        wait();
    }

    void start(std::function<void()> job) {
        wait();
        finished_ = false;
        cancel_ = false;
        worker_ = std::thread(std::move(job));
    }
    // On the dialog's thread, when the job has posted its result: the thread is done.
    void finish() {
        finished_ = true;
        wait();
    }
    bool running() const { return worker_.joinable() && !finished_; }
    void cancel() { cancel_ = true; }
    bool cancelled() const { return cancel_; }
    const std::atomic<bool>* cancel_flag() const { return &cancel_; }

    // The dialog's Start, Cancel and Apply in a button box. Cancel stops the job while it runs
    // and closes the dialog while idle.
    QDialogButtonBox* buttons(QDialog* dialog, QPushButton* start, QPushButton* cancel,
                              QPushButton* apply) {
        auto* box = new QDialogButtonBox;
        box->addButton(start, QDialogButtonBox::ActionRole);
        box->addButton(cancel, QDialogButtonBox::RejectRole);
        box->addButton(apply, QDialogButtonBox::AcceptRole);
        QObject::connect(cancel, &QPushButton::clicked, dialog, [this, dialog] {
            if (running())
                cancel_ = true;
            else
                dialog->reject();
        });
        return box;
    }

  private:
    void wait() {
        if (worker_.joinable()) worker_.join();
    }
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    bool finished_ = false;
};

}  // namespace hil::ui
