#include "PaperView.h"

#include "LivePlot.h"

#include "paper/PaperFigures.h"

#include <QHeaderView>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace magbench {

PaperView::PaperView(QWidget* parent)
    : QWidget(parent), m_table(new QTableWidget(0, 3)),
      m_field(new LivePlot(tr("The paper's sweep: total field, φ = 1° … 361°"), tr("nT"), nullptr,
                           tr("φ (degrees)"))),
      m_shake(new LivePlot(tr("Shake error at 1° steps (adjacent |ΔB|)"), tr("nT"), nullptr,
                           tr("φ (degrees)")))
{
    m_table->setHorizontalHeaderLabels({tr("figure"), tr("MagBench"), tr("the paper")});
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto* plots = new QWidget;
    auto* plotsLayout = new QVBoxLayout(plots);
    plotsLayout->setContentsMargins(0, 0, 0, 0);
    plotsLayout->addWidget(m_field);
    plotsLayout->addWidget(m_shake);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(plots);
    split->addWidget(m_table);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split);
}

void PaperView::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (!m_done)
        run(); // a few milliseconds, and only once
}

void PaperView::run()
{
    m_done = true;
    const PaperReproduction r = reproducePaper();
    const auto figures = paperFigures(r);
    m_table->setRowCount(0);
    QString section;
    for (const auto& f : figures) {
        if (f.section != section) {
            section = f.section;
            const int row = m_table->rowCount();
            m_table->insertRow(row);
            auto* heading = new QTableWidgetItem(section);
            QFont bold = heading->font();
            bold.setBold(true);
            heading->setFont(bold);
            m_table->setItem(row, 0, heading);
        }
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        m_table->setItem(row, 0, new QTableWidgetItem(f.figure));
        m_table->setItem(row, 1, new QTableWidgetItem(f.ours));
        m_table->setItem(row, 2, new QTableWidgetItem(f.printed));
    }
    m_table->resizeColumnsToContents();

    const PaperSweep s = paperSweep(r.fitKnownOffset.params);
    auto points = [&](const std::vector<double>& y) {
        std::vector<QPointF> p;
        for (std::size_t i = 0; i < y.size(); ++i)
            p.emplace_back(s.phiDeg[i], y[i]);
        return p;
    };
    auto shake = [&](const std::vector<double>& y) {
        std::vector<QPointF> p;
        for (std::size_t i = 1; i < y.size(); ++i)
            p.emplace_back(s.phiDeg[i], std::abs(y[i] - y[i - 1]));
        return p;
    };
    const int raw = m_field->addSeries(tr("raw |Y|"), QColor(200, 80, 60));
    const int paper = m_field->addSeries(tr("corrected, Table-1 estimates"), QColor(40, 120, 200));
    m_field->setXRange(s.phiDeg.front(), s.phiDeg.back());
    m_field->setPoints(raw, points(s.raw));
    m_field->setPoints(paper, points(s.correctedPaper));
    const int rawShake = m_shake->addSeries(tr("raw"), QColor(200, 80, 60));
    const int paperShake =
        m_shake->addSeries(tr("corrected, Table-1 estimates"), QColor(40, 120, 200));
    m_shake->setXRange(s.phiDeg[1], s.phiDeg.back());
    m_shake->setPoints(rawShake, shake(s.raw));
    m_shake->setPoints(paperShake, shake(s.correctedPaper));
}

int PaperView::rows() const
{
    return m_table->rowCount();
}

QString PaperView::cell(int row, int column) const
{
    const auto* item = m_table->item(row, column);
    return item ? item->text() : QString();
}

} // namespace magbench
