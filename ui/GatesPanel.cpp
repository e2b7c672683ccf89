#include "GatesPanel.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace magbench {

QString GatesPanel::gateToolTip(const Gate& g)
{
    QString tip = QStringLiteral("<b>%1</b>: %2")
                      .arg(g.label.toHtmlEscaped(), g.brief().section(": ", 1, -1).toHtmlEscaped());
    if (const GateInfo* info = gateInfo(g.name)) {
        tip += QStringLiteral("<br>") + info->meaning.toHtmlEscaped();
        tip += QStringLiteral("<br>") + tr("When it fails: %1").arg(info->remedy.toHtmlEscaped());
    } else if (!g.hint.isEmpty()) {
        tip += QStringLiteral("<br>") + tr("When it fails: %1").arg(g.hint.toHtmlEscaped());
    }
    return tip;
}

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
    m_table->setObjectName("gateTable");
    m_table->setToolTip(tr("Each quality gate of the fit: pass or FAIL, its value and what it "
                           "needs. Point at a row for what it checks and what to do."));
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
        auto* text = new QTableWidgetItem(g.describe());
        const QString tip = gateToolTip(g);
        light->setToolTip(tip);
        text->setToolTip(tip);
        m_table->setItem(i, 0, light);
        m_table->setItem(i, 1, text);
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
bool GatesPanel::tableShown() const
{
    return m_table->isVisibleTo(this);
}

} // namespace magbench
