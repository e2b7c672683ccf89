#include "VerdictBanner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace magbench {

VerdictBanner::VerdictBanner(bool closable, QWidget* parent) : QFrame(parent), m_label(new QLabel)
{
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    // As tall as its text wrapped, never squeezed to a line by a short window.
    QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Minimum);
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
    m_label->setSizePolicy(policy);
    m_label->setWordWrap(true);
    m_label->setTextFormat(Qt::RichText);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 6, 8, 6);
    layout->addWidget(m_label, 1);
    if (closable) {
        m_close = new QPushButton(tr("Close"));
        m_close->setObjectName("bannerClose");
        m_close->setToolTip(tr("Put the verified profile away: back to the live fit"));
        connect(m_close, &QPushButton::clicked, this, &VerdictBanner::closeRequested);
        layout->addWidget(m_close, 0, Qt::AlignTop);
    }
    say(Kind::Neutral, QString(), QString());
}

void VerdictBanner::say(Kind kind, const QString& word, const QString& detail)
{
    const QString said = word.isEmpty()     ? detail
                         : detail.isEmpty() ? word
                                            : word + QStringLiteral(" — ") + detail;
    if (kind == m_kind && said == m_text && !m_label->text().isEmpty())
        return; // said 30 times a second, drawn once
    m_kind = kind;
    m_text = said;
    // Strong colours with white text for a verdict; the palette's own for the rest, so it reads
    // on light and dark desktops alike.
    QColor background, text;
    switch (kind) {
    case Kind::Pass:
        background = QColor(27, 122, 52);
        text = Qt::white;
        break;
    case Kind::Fail:
        background = QColor(183, 28, 28);
        text = Qt::white;
        break;
    case Kind::Verify:
        background = QColor(21, 101, 192);
        text = Qt::white;
        break;
    case Kind::Neutral:
        background = palette().color(QPalette::AlternateBase);
        text = palette().color(QPalette::Text);
        break;
    }
    QPalette p = palette();
    p.setColor(QPalette::Window, background);
    p.setColor(QPalette::WindowText, text);
    setPalette(p);
    QPalette lp = m_label->palette();
    lp.setColor(QPalette::WindowText, text);
    lp.setColor(QPalette::Text, text);
    m_label->setPalette(lp);
    QString html = QStringLiteral("<b>%1</b>").arg(word.toHtmlEscaped());
    if (!detail.isEmpty())
        html += (word.isEmpty() ? QString() : QStringLiteral(" — ")) + detail.toHtmlEscaped();
    m_label->setText(html);
    keepTextHeight();
}

void VerdictBanner::resizeEvent(QResizeEvent* event)
{
    QFrame::resizeEvent(event);
    keepTextHeight();
}

void VerdictBanner::keepTextHeight()
{
    const int width = m_label->width();
    if (width > 0)
        m_label->setMinimumHeight(m_label->heightForWidth(width));
}

QString VerdictBanner::text() const
{
    return m_text;
}

} // namespace magbench
