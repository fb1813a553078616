#include "app/autosave.h"

#include "app/spine_document.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>
#include <QUuid>

#include <algorithm>

namespace spine::app {

namespace {

constexpr const char* kIntervalKey = "autosave/intervalMinutes";

QString infoPathOf(const QString& copy) {
    return copy + QStringLiteral(".info");
}
QString lockPathOf(const QString& copy) {
    return copy + QStringLiteral(".lock");
}

} // namespace

Autosave::Autosave(SpineDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_timer(new QTimer(this)) {
    m_path = QDir(directory())
                 .filePath(QUuid::createUuid().toString(QUuid::WithoutBraces) +
                           QStringLiteral(".spinelab"));
    m_lock = std::make_unique<QLockFile>(lockPathOf(m_path));
    m_lock->setStaleLockTime(0); // held for the whole run: only a dead owner makes it stale
    m_lock->tryLock(0);
    m_timer->setInterval(intervalMinutes() * 60 * 1000);
    connect(m_timer, &QTimer::timeout, this, [this] {
        QString error;
        if (!saveNow(&error))
            emit failed(error);
    });
    m_timer->start();
    // A saved (clean) document needs no copy.
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (clean && !m_document->isModified())
            removeCopy();
    });
    connect(m_document, &SpineDocument::titleChanged, this, [this] {
        if (!m_document->isModified())
            removeCopy();
    });
}

Autosave::~Autosave() {
    m_lock->unlock();
    QFile::remove(lockPathOf(m_path));
}

QString Autosave::directory() {
    const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
                            .filePath(QStringLiteral("autosave"));
    QDir().mkpath(dir);
    return dir;
}

int Autosave::intervalMinutes() {
    return std::max(1, QSettings().value(QLatin1String(kIntervalKey), 3).toInt());
}

bool Autosave::saveNow(QString* error) {
    if (!m_document->isModified()) {
        removeCopy();
        return true;
    }
    if (!m_document->writeCopy(m_path, error))
        return false;
    QSettings info(infoPathOf(m_path), QSettings::IniFormat);
    info.setValue(QStringLiteral("original"), m_document->filePath());
    info.setValue(QStringLiteral("name"), m_document->displayName());
    info.setValue(QStringLiteral("saved"), QDateTime::currentDateTimeUtc());
    info.sync();
    if (info.status() != QSettings::NoError) {
        if (error != nullptr)
            *error = tr("The autosave information \"%1\" could not be written.")
                         .arg(QDir::toNativeSeparators(infoPathOf(m_path)));
        return false;
    }
    return true;
}

void Autosave::removeCopy() {
    QFile::remove(m_path);
    QFile::remove(infoPathOf(m_path));
}

QList<RecoverableProject> Autosave::findRecoverable() {
    QList<RecoverableProject> found;
    const QDir dir(directory());
    for (const QFileInfo& f :
         dir.entryInfoList({QStringLiteral("*.spinelab")}, QDir::Files, QDir::Time)) {
        // A live instance holds the lock on its copy; a dead one's lock is stale and is taken.
        QLockFile lock(lockPathOf(f.absoluteFilePath()));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue;
        lock.unlock();
        QSettings info(infoPathOf(f.absoluteFilePath()), QSettings::IniFormat);
        RecoverableProject r;
        r.autosavePath = f.absoluteFilePath();
        r.originalPath = info.value(QStringLiteral("original")).toString();
        r.displayName = info.value(QStringLiteral("name"), f.fileName()).toString();
        r.saved = info.value(QStringLiteral("saved"), f.lastModified()).toDateTime();
        found << r;
    }
    return found;
}

void Autosave::discard(const RecoverableProject& r) {
    QFile::remove(r.autosavePath);
    QFile::remove(infoPathOf(r.autosavePath));
    QFile::remove(lockPathOf(r.autosavePath));
}

} // namespace spine::app
