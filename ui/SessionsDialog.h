#pragma once

#include "history/SessionStore.h"

#include <QDialog>

class QPushButton;
class QTableWidget;

namespace magbench {

/// File → Sessions…: the sessions the store keeps, newest first (when, from where, how big,
/// saved as which sensor's profile), each to open as a recording or to remove (asked; an unsaved
/// one in louder words; the session being recorded never).
class SessionsDialog : public QDialog
{
    Q_OBJECT

public:
    SessionsDialog(const SessionStore& store, const QString& current, QWidget* parent = nullptr);
    /// The recording chosen to open (its session.csv), once accepted.
    QString chosen() const { return m_chosen; }
    QTableWidget* table() const { return m_table; }
    int rows() const;

private:
    void reload();
    const StoredSession* selected() const;
    void removeSelected();

    const SessionStore& m_store;
    QString m_current;
    std::vector<StoredSession> m_sessions;
    QTableWidget* m_table;
    QPushButton* m_open;
    QPushButton* m_remove;
    QString m_chosen;
};

} // namespace magbench
