#include "ResultPanel.h"

#include "calibration/Calibration.h"
#include "fit/ParameterText.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace magbench {
namespace {

QTableWidget* table(const QStringList& header)
{
    auto* t = new QTableWidget(0, static_cast<int>(header.size()));
    t->setHorizontalHeaderLabels(header);
    t->verticalHeader()->hide();
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
    return t;
}

QTableWidgetItem* cell(const QString& text)
{
    return new QTableWidgetItem(text);
}

QString nt(double v)
{
    return std::isfinite(v) ? QString::number(v, 'f', 1) : QStringLiteral("—");
}

} // namespace

ResultPanel::ResultPanel(QWidget* parent)
    : QWidget(parent), m_headline(new QLabel),
      m_ladder(table({tr("model"), tr("parameters"), tr("rms (nT)"),
                      tr("held out by orientation (nT)"), tr("BIC"), tr("plausible")})),
      m_parameters(table({tr("parameter"), tr("estimate"), tr("1σ")})), m_correlation(table({})),
      m_verdict(new QLabel)
{
    QFont bold = m_headline->font();
    bold.setBold(true);
    m_headline->setFont(bold);
    m_headline->setWordWrap(true);
    m_verdict->setWordWrap(true);
    m_headline->setText(tr("No fit yet."));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_headline);
    layout->addWidget(new QLabel(tr("Model ladder (the same samples, simplest first)")));
    layout->addWidget(m_ladder, 2);
    layout->addWidget(new QLabel(tr("Parameters of the chosen model")));
    layout->addWidget(m_parameters, 3);
    layout->addWidget(new QLabel(tr("Correlations")));
    layout->addWidget(m_correlation, 3);
    layout->addWidget(m_verdict);
    setMinimumSize(420, 420);
}

void ResultPanel::show(const CalibrationResult& r, const QString& source)
{
    if (!r.ok) {
        m_headline->setText(tr("%1: no calibration — %2").arg(source, r.error));
        return;
    }
    m_headline->setText(tr("%1: %2 (%3). %4")
                            .arg(source, scalarmodel::name(r.fit.model),
                                 r.passed ? tr("PASS") : tr("FAIL"), r.recommendation));
    m_ladder->setRowCount(static_cast<int>(r.ladder.size()));
    for (int i = 0; i < static_cast<int>(r.ladder.size()); ++i) {
        const LadderRow& row = r.ladder[static_cast<std::size_t>(i)];
        QString name = scalarmodel::name(row.model);
        if (row.model == r.recommended)
            name += tr("  ← recommended");
        m_ladder->setItem(i, 0, cell(name));
        m_ladder->setItem(i, 1, cell(QString::number(row.parameters)));
        m_ladder->setItem(i, 2, cell(row.ok ? nt(row.residualRms) : row.error));
        m_ladder->setItem(i, 3, cell(row.ok ? nt(row.heldOutRms) : QString()));
        m_ladder->setItem(i, 4, cell(row.ok ? QString::number(row.bic, 'f', 0) : QString()));
        m_ladder->setItem(i, 5,
                          cell(row.plausible ? tr("yes") : tr("no: %1").arg(row.implausible)));
    }
    const ParameterAssessment& a = r.fit.stats;
    m_parameters->setRowCount(a.size());
    std::vector<int> shown;
    for (int i = 0; i < a.size(); ++i) {
        m_parameters->setItem(i, 0, cell(a.names[i]));
        if (a.held[i]) {
            m_parameters->setItem(i, 1, cell(QString::number(a.values[i], 'g', 10)));
            m_parameters->setItem(i, 2, cell(tr("held")));
        } else if (!a.determined[i]) {
            m_parameters->setItem(i, 1, cell(tr("undetermined")));
            m_parameters->setItem(i, 2, cell(QStringLiteral("—")));
        } else {
            const ParameterFigures f = parameterFigures(a.names[i], a.values[i], a.sigma[i]);
            m_parameters->setItem(i, 1, cell(f.value));
            // The orientations covered cannot pin it down: said beside its σ, not only below.
            const bool poor = a.isPoorlyDetermined(a.names[i]);
            m_parameters->setItem(i, 2,
                                  cell(poor ? tr("%1 (poorly determined)").arg(f.sigma) : f.sigma));
            shown.push_back(i);
        }
    }
    const int n = static_cast<int>(shown.size());
    m_correlation->clear();
    m_correlation->setRowCount(n);
    m_correlation->setColumnCount(n);
    QStringList names;
    for (int i : shown)
        names << a.names[i];
    m_correlation->setHorizontalHeaderLabels(names);
    m_correlation->setVerticalHeaderLabels(names);
    m_correlation->verticalHeader()->show();
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const double c = a.correlation(shown[static_cast<std::size_t>(i)],
                                           shown[static_cast<std::size_t>(j)]);
            auto* item = cell(QString::number(c, 'f', 2));
            item->setTextAlignment(Qt::AlignCenter);
            // Strong correlations stand out; the diagonal stays plain.
            if (i != j && std::abs(c) > 0.5) {
                QColor warn = std::abs(c) > 0.9 ? QColor(220, 50, 50) : QColor(230, 170, 40);
                warn.setAlpha(110);
                item->setBackground(warn);
            }
            m_correlation->setItem(i, j, item);
        }
    }
    m_verdict->setText(verdictLines(VerdictFacts::of(a)).join('\n'));
}

void ResultPanel::clear()
{
    m_headline->setText(tr("No fit yet."));
    m_ladder->setRowCount(0);
    m_parameters->setRowCount(0);
    m_correlation->clear();
    m_correlation->setRowCount(0);
    m_correlation->setColumnCount(0);
    m_verdict->clear();
}

QString ResultPanel::headline() const
{
    return m_headline->text();
}
QString ResultPanel::verdict() const
{
    return m_verdict->text();
}
int ResultPanel::ladderRows() const
{
    return m_ladder->rowCount();
}
int ResultPanel::parameterRows() const
{
    return m_parameters->rowCount();
}
QString ResultPanel::parameterText(int row, int column) const
{
    const QTableWidgetItem* item = m_parameters->item(row, column);
    return item ? item->text() : QString();
}

} // namespace magbench
