#include "app/solve_runner.h"

#include <QThread>

#include <exception>
#include <utility>

namespace spine::app {

SolveRunner::SolveRunner(QObject* parent) : QObject(parent) {}

SolveRunner::~SolveRunner() {
    cancel();
    wait(-1);
}

bool SolveRunner::isRunning() const {
    return m_thread != nullptr && m_thread->isRunning();
}

bool SolveRunner::start(const engine::SpineCase& c,
                        std::shared_ptr<const engine::SpineAnatomy> anatomy) {
    if (isRunning())
        return false;
    if (m_thread != nullptr) {
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
    m_cancel = false;
    {
        const std::lock_guard lock(m_mutex);
        m_case = std::make_shared<const engine::SpineCase>(c);
        m_outcome.reset();
        m_error.clear();
    }
    auto solving = m_case;
    m_thread = QThread::create([this, solving, anatomy] {
        engine::SolveControl control;
        control.anatomy = anatomy;
        control.cancel = &m_cancel;
        control.progress = [this](int done, int total, const std::string& stage) {
            emit progress(done, total, QString::fromStdString(stage));
        };
        try {
            auto outcome =
                std::make_shared<engine::CaseOutcome>(engine::solveSpineCase(*solving, control));
            const std::lock_guard lock(m_mutex);
            m_outcome = std::move(outcome);
        } catch (const std::exception& e) {
            const std::lock_guard lock(m_mutex);
            m_error = QString::fromLocal8Bit(e.what());
        }
    });
    // finished() of the QThread is emitted in the worker; the queued connection delivers ours in
    // this object's (the GUI) thread after the results are stored.
    connect(m_thread, &QThread::finished, this, &SolveRunner::finished, Qt::QueuedConnection);
    m_thread->start();
    return true;
}

void SolveRunner::cancel() {
    m_cancel = true;
}

bool SolveRunner::wait(int ms) {
    if (m_thread == nullptr)
        return true;
    return ms < 0 ? m_thread->wait() : m_thread->wait(QDeadlineTimer(ms));
}

std::shared_ptr<const engine::SpineCase> SolveRunner::solvedCase() const {
    const std::lock_guard lock(m_mutex);
    return m_case;
}

std::shared_ptr<const engine::CaseOutcome> SolveRunner::outcome() const {
    const std::lock_guard lock(m_mutex);
    return m_outcome;
}

QString SolveRunner::error() const {
    const std::lock_guard lock(m_mutex);
    return m_error;
}

} // namespace spine::app
