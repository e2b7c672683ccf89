#include "GatesPanel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace magbench {

GatesPanel::GatesPanel(QWidget* parent)
    : QWidget(parent), m_table(new QTableWidget(0, 2)), m_verdict(new QLabel)
{
    m_table->setHorizontalHeaderLabels({tr(""), tr("gate")});
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setColumnWidth(0, 28);
    QFont bold = m_verdict->font();
    bold.setBold(true);
    m_verdict->setFont(bold);
    m_verdict->setWordWrap(true);
    m_verdict->setText(tr("No fit yet: the gates appear once enough directions are covered."));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_verdict);
    layout->addWidget(m_table);
    auto* finish = new QPushButton(tr("Finish now"));
    finish->setToolTip(tr("Fit what is collected and stop, with the gates as they stand "
                          "(Ctrl+Return)"));
    finish->setObjectName("finishNow");
    connect(finish, &QPushButton::clicked, this, &GatesPanel::finishRequested);
    // What follows a calibration, one click each.
    auto* save = new QPushButton(tr("Save profile…"));
    auto* certificate = new QPushButton(tr("Certificate…"));
    auto* write = new QPushButton(tr("Write to device"));
    write->setToolTip(tr("Send the calibration to a MotionCal-protocol device and confirm its "
                         "echo (Ctrl+W)"));
    connect(save, &QPushButton::clicked, this, &GatesPanel::saveRequested);
    connect(certificate, &QPushButton::clicked, this, &GatesPanel::certificateRequested);
    connect(write, &QPushButton::clicked, this, &GatesPanel::writeRequested);
    auto* row = new QHBoxLayout;
    row->addWidget(save);
    row->addWidget(certificate);
    row->addWidget(write);
    row->addStretch(1);
    row->addWidget(finish);
    layout->addLayout(row);
}

void GatesPanel::setGates(const std::vector<Gate>& gates, const QString& summary)
{
    m_table->setRowCount(static_cast<int>(gates.size()));
    for (int i = 0; i < static_cast<int>(gates.size()); ++i) {
        const Gate& g = gates[static_cast<std::size_t>(i)];
        auto* light = new QTableWidgetItem(g.pass ? QStringLiteral("●") : QStringLiteral("●"));
        light->setForeground(g.pass ? QColor(40, 170, 80) : QColor(220, 50, 50));
        light->setTextAlignment(Qt::AlignCenter);
        m_table->setItem(i, 0, light);
        m_table->setItem(i, 1, new QTableWidgetItem(g.describe()));
    }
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
