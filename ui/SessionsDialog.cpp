#include "SessionsDialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace magbench {
namespace {

/// A session's start as the table and the questions show it.
QString when(const QDateTime& t, bool seconds = false)
{
    return t.toLocalTime().toString(seconds ? QStringLiteral("yyyy-MM-dd HH:mm:ss") // notr
                                            : QStringLiteral("yyyy-MM-dd HH:mm"));  // notr
}

} // namespace

SessionsDialog::SessionsDialog(const SessionStore& store, const QString& current, QWidget* parent)
    : QDialog(parent), m_store(store), m_current(QFileInfo(current).absoluteFilePath()),
      m_table(new QTableWidget), m_open(new QPushButton(tr("Open as recording"))),
      m_remove(new QPushButton(tr("Remove…")))
{
    setWindowTitle(tr("Sessions kept"));
    setObjectName("sessionsDialog");
    auto* where = new QLabel(tr("Every live session's samples and bytes, as they arrived, in %1")
                                 .arg(QDir::toNativeSeparators(store.root())));
    where->setWordWrap(true);
    where->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_table->setColumnCount(4);
    m_table->setHorizontalHeaderLabels({tr("Started"), tr("Source"), tr("Size"), tr("Saved")});
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setObjectName("sessionsTable");
    m_open->setObjectName("openSession");
    m_remove->setObjectName("removeSession");
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->addButton(m_open, QDialogButtonBox::AcceptRole);
    buttons->addButton(m_remove, QDialogButtonBox::ActionRole);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_open, &QPushButton::clicked, this, [this] {
        if (const StoredSession* s = selected()) {
            m_chosen = s->csvPath;
            accept();
        }
    });
    connect(m_remove, &QPushButton::clicked, this, &SessionsDialog::removeSelected);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
        const StoredSession* s = selected();
        m_open->setEnabled(s && QFileInfo::exists(s->csvPath));
        m_remove->setEnabled(s && QFileInfo(s->csvPath).absoluteFilePath() != m_current);
    });
    connect(m_table, &QTableWidget::cellDoubleClicked, m_open, &QPushButton::click);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(where);
    layout->addWidget(m_table, 1);
    layout->addWidget(buttons);
    resize(720, 420);
    reload();
}

int SessionsDialog::rows() const
{
    return m_table->rowCount();
}

void SessionsDialog::reload()
{
    m_sessions = m_store.list();
    m_table->setRowCount(static_cast<int>(m_sessions.size()));
    const QLocale locale;
    for (int i = 0; i < static_cast<int>(m_sessions.size()); ++i) {
        const StoredSession& s = m_sessions[static_cast<std::size_t>(i)];
        const bool current = QFileInfo(s.csvPath).absoluteFilePath() == m_current;
        QString started = when(s.started, true);
        if (current)
            started += tr(" (this session)");
        const QString saved = s.saved() ? tr("yes, sensor %1").arg(s.sensorId) : tr("not saved");
        const QStringList cells{started, s.source, locale.formattedDataSize(s.bytes), saved};
        for (int c = 0; c < cells.size(); ++c)
            m_table->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
    m_table->resizeColumnsToContents();
    m_open->setEnabled(false);
    m_remove->setEnabled(false);
    if (!m_sessions.empty())
        m_table->selectRow(0);
}

const StoredSession* SessionsDialog::selected() const
{
    const int row = m_table->currentRow();
    return row >= 0 && row < static_cast<int>(m_sessions.size())
               ? &m_sessions[static_cast<std::size_t>(row)]
               : nullptr;
}

void SessionsDialog::removeSelected()
{
    const StoredSession* s = selected();
    if (!s || QFileInfo(s->csvPath).absoluteFilePath() == m_current)
        return;
    QMessageBox box(s->saved() ? QMessageBox::Question : QMessageBox::Warning, tr("Remove session"),
                    s->saved() ? tr("Remove the session of %1? Its profile (sensor %2) stays; "
                                    "its raw data goes.")
                                     .arg(when(s->started), s->sensorId)
                               : tr("Remove the session of %1? It was never saved: its raw data "
                                    "is all there is of it, and it goes for good.")
                                     .arg(when(s->started)),
                    QMessageBox::NoButton, this);
    box.setObjectName("removeSessionQuestion");
    QPushButton* remove = box.addButton(tr("Remove"), QMessageBox::DestructiveRole);
    remove->setObjectName("remove");
    box.setDefaultButton(box.addButton(QMessageBox::Cancel));
    box.exec();
    if (box.clickedButton() != remove)
        return;
    QString error;
    if (!m_store.remove(*s, &error))
        QMessageBox::warning(this, tr("Not removed"), error);
    reload();
}

} // namespace magbench
