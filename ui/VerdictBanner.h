#pragma once

#include <QFrame>

class QLabel;
class QPushButton;

namespace magbench {

/// A strip across the window that cannot be missed: what is going on (the step, a PASS, a FAIL,
/// a profile being verified) in a word and a sentence, on a colour that repeats the word and
/// never replaces it. Optionally with a Close button.
class VerdictBanner : public QFrame
{
    Q_OBJECT

public:
    enum class Kind {
        Neutral, ///< nothing to judge: connect, collecting
        Pass,
        Fail,
        Verify, ///< a profile applied to what is on show
    };

    explicit VerdictBanner(bool closable = false, QWidget* parent = nullptr);

    /// `word` in bold ("PASS", "FAIL", "Step 2 of 4"), then `detail`.
    void say(Kind kind, const QString& word, const QString& detail);
    Kind kind() const { return m_kind; }
    /// The whole text as read: "PASS — paper9, residual 45.5 nT …".
    QString text() const;

Q_SIGNALS:
    void closeRequested();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    /// Keeps the whole wrapped text in view, however short the window: layouts squeeze a
    /// word-wrapped label to one line otherwise.
    void keepTextHeight();

    QLabel* m_label;
    QPushButton* m_close = nullptr;
    Kind m_kind = Kind::Neutral;
    QString m_text;
};

} // namespace magbench
