#pragma once

#include "io/DisplayUnits.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <memory>

class QLabel;
class QTableWidget;
class QToolButton;

namespace magbench {

struct CalibrationResult;
class VerdictBanner;

/// The fit in the words of the bench first: the verdict, the hard-iron offset, the soft-iron
/// matrix, the field, the residual and the coverage; then the model's parameters ± σ in natural
/// units (the paper's nine for paper9); behind "Details" the model ladder with its BIC, the
/// correlations and the identifiability verdict, each with a sentence on what it means.
class ResultPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ResultPanel(QWidget* parent = nullptr);
    ~ResultPanel() override;
    void show(const CalibrationResult& result, const QString& source);
    /// Nothing fitted: a new session.
    void clear();
    /// The unit fields are shown in (nT by default); what is on show is shown again in it.
    void setDisplayUnit(DisplayUnit unit);
    DisplayUnit displayUnit() const { return m_unit; }

    /// The verdict, first: "PASS — Recording: this calibration is good to use."
    QString headline() const;
    /// The headline and the bench's words below it, one line each: "Hard-iron offset: …".
    QString summaryText() const;
    QString verdict() const;
    int ladderRows() const;
    /// A header of the ladder's table ("model", "BIC" …).
    QString ladderHeader(int column) const;
    int parameterRows() const;
    /// A cell's text of the parameter table (column 0 symbol, 1 value, 2 σ, 3 meaning).
    QString parameterText(int row, int column) const;
    /// The ladder, correlations and identifiability are on show (collapsed at first).
    bool detailsShown() const;
    void setDetailsShown(bool shown);

protected:
    void changeEvent(QEvent* event) override;

private:
    void render();
    void showLadder(const CalibrationResult& r);
    void showParameters(const CalibrationResult& r);
    void showCorrelations(const CalibrationResult& r);

    VerdictBanner* m_headline;
    QLabel* m_summary;
    QLabel* m_parametersTitle;
    QLabel* m_parametersNote;
    QTableWidget* m_parameters;
    QToolButton* m_detailsButton;
    QWidget* m_details;
    QLabel* m_ladderNote;
    QTableWidget* m_ladder;
    QTableWidget* m_correlation;
    QLabel* m_verdict;

    DisplayUnit m_unit = DisplayUnit::NanoTesla;
    std::unique_ptr<CalibrationResult> m_shown; ///< what is on show, to show again
    QString m_source;
    QStringList m_summaryLines; ///< the plain text of the summary
};

} // namespace magbench
