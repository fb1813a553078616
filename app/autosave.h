// Autosave and crash recovery. While a document has unsaved changes it is written every few
// minutes (View ▸ Preferences is not needed: QSettings "autosave/intervalMinutes", default 3) to
// the user's application data folder, never over the user's own file. A clean save or a normal
// quit removes the copy; after a crash the copy is left, and the next start offers to recover it.
// Each running SpineLab holds a lock on its own copy, so two instances never take each other's.
#pragma once

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QString>

#include <memory>

class QLockFile;
class QTimer;

namespace spine::app {

class SpineDocument;

/// An autosaved copy left by a SpineLab that did not quit normally.
struct RecoverableProject {
    QString autosavePath; ///< the copy
    QString originalPath; ///< the project file it belonged to ("" = untitled)
    QString displayName;  ///< the document's name at the time
    QDateTime saved;      ///< when the copy was written
};

class Autosave : public QObject {
    Q_OBJECT
public:
    Autosave(SpineDocument* document, QObject* parent = nullptr);
    ~Autosave() override;

    /// The folder holding autosaved copies (created on demand).
    static QString directory();
    /// Copies left by instances that are no longer running, newest first.
    static QList<RecoverableProject> findRecoverable();
    /// Removes a recoverable copy (after recovering or when the user discards it).
    static void discard(const RecoverableProject& r);

    /// Minutes between autosaves (from QSettings; at least 1).
    static int intervalMinutes();

    /// Writes the copy now if the document has unsaved changes, and removes it if it has none.
    /// False with *error if the copy could not be written (the document is unaffected).
    bool saveNow(QString* error = nullptr);
    /// Removes this instance's copy (the document was saved or the window closes normally).
    void removeCopy();

    QString copyPath() const { return m_path; }

signals:
    /// An autosave failed (e.g. the disk is full); the message names the file.
    void failed(const QString& message);

private:
    SpineDocument* m_document;
    QTimer* m_timer;
    QString m_path;
    std::unique_ptr<QLockFile> m_lock;
};

} // namespace spine::app
