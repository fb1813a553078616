// Runs a load case's solve on a worker thread, so the window stays responsive: progress as the
// load steps / time steps complete, cancel between steps. The case is copied: the user may go on
// editing while it solves.
#pragma once

#include "engine/cases/spine_case.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <mutex>

class QThread;

namespace spine::app {

class SolveRunner : public QObject {
    Q_OBJECT
public:
    explicit SolveRunner(QObject* parent = nullptr);
    /// Cancels a running solve and waits for its thread.
    ~SolveRunner() override;

    bool isRunning() const;
    /// Starts solving `c` (false if a solve is already running).
    /// `anatomy`: the case's spine already built (the document's), so the solve does not build
    /// it again; nullptr: the solve builds it.
    bool start(const engine::SpineCase& c,
               std::shared_ptr<const engine::SpineAnatomy> anatomy = nullptr);
    /// Asks the running solve to stop after the current step (finished() follows).
    void cancel();
    /// Waits for the worker (for closing and tests). True if it ended within `ms`.
    bool wait(int ms);

    /// After finished(): the case solved and its outcome (null if the case was refused; then
    /// error() says why). Outcome.report says whether the solve converged or was cancelled.
    std::shared_ptr<const engine::SpineCase> solvedCase() const;
    std::shared_ptr<const engine::CaseOutcome> outcome() const;
    QString error() const;

signals:
    /// `done` of `total` steps completed (from the worker thread, delivered queued).
    void progress(int done, int total, const QString& stage);
    /// The solve ended (converged, failed, cancelled or refused).
    void finished();

private:
    QThread* m_thread = nullptr;
    std::atomic<bool> m_cancel{false};
    mutable std::mutex m_mutex;
    std::shared_ptr<const engine::SpineCase> m_case;
    std::shared_ptr<const engine::CaseOutcome> m_outcome;
    QString m_error;
};

} // namespace spine::app
