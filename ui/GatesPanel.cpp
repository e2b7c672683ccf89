#include "GatesPanel.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace magbench {

GatesPanel::GatesPanel(QWidget* parent)
    : QWidget(parent), m_table(new QTableWidget(0, 2)), m_verdict(new QLabel)
{
    m_table->setHorizontalHeaderLabels({tr(""), tr("gate")});
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    QFont bold = m_verdict->font();
    bold.setBold(true);
    m_verdict->setFont(bold);
    m_verdict->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_verdict);
    layout->addWidget(m_table);
    m_table->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    // Three rows at least, so that a short window scrolls the list rather than cutting it.
    m_table->setMinimumHeight(m_table->horizontalHeader()->sizeHint().height() +
                              3 * m_table->verticalHeader()->defaultSectionSize() + 4);
    layout->setContentsMargins(0, 0, 0, 0);
    clear();
}

void GatesPanel::clear()
{
    m_table->setRowCount(0);
    m_table->hide(); // an empty table says nothing the line above does not
    m_table->setMaximumHeight(m_table->minimumHeight());
    m_verdict->setText(tr("No fit yet: the gates appear once enough directions are covered."));
}

void GatesPanel::setGates(const std::vector<Gate>& gates, const QString& summary)
{
    m_table->setVisible(!gates.empty());
    m_table->setRowCount(static_cast<int>(gates.size()));
    for (int i = 0; i < static_cast<int>(gates.size()); ++i) {
        const Gate& g = gates[static_cast<std::size_t>(i)];
        // The word beside the light: colour is never the only cue.
        auto* light = new QTableWidgetItem(g.pass ? tr("● pass") : tr("● FAIL"));
        light->setForeground(g.pass ? QColor(40, 170, 80) : QColor(220, 50, 50));
        light->setTextAlignment(Qt::AlignCenter);
        m_table->setItem(i, 0, light);
        m_table->setItem(i, 1, new QTableWidgetItem(g.describe()));
    }
    m_table->resizeRowsToContents();
    // As tall as its rows and no taller, so the map above keeps the room; a short window
    // scrolls the list (never below three rows).
    int height = m_table->horizontalHeader()->height() + 2 * m_table->frameWidth();
    for (int i = 0; i < m_table->rowCount(); ++i)
        height += m_table->rowHeight(i);
    m_table->setMaximumHeight(std::max(height, m_table->minimumHeight()));
    m_verdict->setText(summary);
}

QString GatesPanel::verdict() const
{
    return m_verdict->text();
}
int GatesPanel::rows() const
{
    return m_table->rowCount();
}

} // namespace magbench
