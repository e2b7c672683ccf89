#include "HelpDialog.h"

#include "StepPicture.h"

#include "analysis/QualityGates.h"
#include "calibration/CollectionSession.h"

#include <Eigen/Core>
#include <ceres/version.h>

#include <QAction>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSet>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace magbench {
namespace {

/// A page that scrolls when the dialog is short, its content at the top.
QScrollArea* scrolling(QWidget* content)
{
    auto* scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    return scroll;
}

QLabel* wrapped(const QString& text)
{
    auto* label = new QLabel(text);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    return label;
}

/// What an action does, as its menu says it without the mnemonic and the ellipsis.
QString plainText(const QAction* a)
{
    QString t = a->text();
    t.remove(QLatin1Char('&'));
    if (t.endsWith(QChar(0x2026)))
        t.chop(1);
    return t.trimmed();
}

void collect(const QList<QAction*>& actions, QList<const QAction*>& out, QSet<const QAction*>& seen)
{
    for (const QAction* a : actions) {
        if (a->menu())
            collect(a->menu()->actions(), out, seen);
        else if (!a->shortcut().isEmpty() && !seen.contains(a)) {
            seen.insert(a);
            out << a;
        }
    }
}

} // namespace

HelpDialog::HelpDialog(QWidget* window, Page page, QWidget* parent)
    : QDialog(parent ? parent : window), m_tabs(new QTabWidget)
{
    setWindowTitle(tr("MagBench help"));
    m_tabs->addTab(guidePage(), tr("Quick guide"));
    m_tabs->addTab(gatesPage(), tr("Quality gates"));
    m_tabs->addTab(shortcutsPage(window), tr("Keyboard shortcuts"));
    m_tabs->addTab(aboutPage(), tr("About"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    buttons->button(QDialogButtonBox::Close)->setToolTip(tr("Close the help"));
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs, 1);
    layout->addWidget(buttons);
    resize(720, 540);
    showPage(page);
}

void HelpDialog::showPage(Page page)
{
    m_tabs->setCurrentIndex(static_cast<int>(page));
}

HelpDialog::Page HelpDialog::page() const
{
    return static_cast<Page>(m_tabs->currentIndex());
}

QWidget* HelpDialog::guidePage()
{
    auto* content = new QWidget;
    auto* grid = new QGridLayout(content);
    grid->setColumnStretch(1, 1);
    grid->setVerticalSpacing(10);
    grid->addWidget(wrapped(tr("Connect the magnetometer (or start the simulated one), type the "
                               "sensor's serial number, and turn the sensor as each step says. "
                               "Samples are kept only when their field direction is new; the map "
                               "fills as you turn, and the fit runs by itself. Keep away from "
                               "iron, magnets and running electronics.")),
                    0, 0, 1, 2);
    const auto& steps = CollectionSession::steps();
    int row = 1;
    for (int i = 0; i < static_cast<int>(steps.size()); ++i, ++row) {
        const GuidanceStep& s = steps[static_cast<std::size_t>(i)];
        auto* picture = new StepPicture;
        picture->setStep(i);
        picture->setObjectName(QStringLiteral("guidePicture%1").arg(i + 1));
        const QString title = tr("Step %1 of %2: %3").arg(i + 1).arg(steps.size()).arg(s.title);
        m_stepTitles << title;
        // The last step has no coverage of its own to reach: it ends when every gate passes
        // (the coverage gate needs 70 % by default; PASS often comes at 75–85 %).
        const bool last = i + 1 == static_cast<int>(steps.size());
        const QString ends =
            last ? tr("It ends when every gate passes: the coverage gate needs %1 %, and more "
                      "coverage makes a better calibration.")
                       .arg(std::lround(100.0 * GateThresholds{}.minCoverage))
                 : tr("The step ends at %1 % coverage.").arg(std::lround(100.0 * s.untilCoverage));
        auto* text = wrapped(QStringLiteral("<b>%1</b><br>%2<br><i>%3</i>")
                                 .arg(title.toHtmlEscaped(), s.instruction.toHtmlEscaped(), ends));
        grid->addWidget(picture, row, 0, Qt::AlignTop);
        grid->addWidget(text, row, 1);
    }
    auto* done = new StepPicture;
    done->setStep(StepPicture::kDone);
    grid->addWidget(done, row, 0, Qt::AlignTop);
    grid->addWidget(wrapped(tr("<b>Done</b><br>When every quality gate passes the bench says PASS "
                               "(and beeps, if the bench settings say so). Save the profile "
                               "(Ctrl+S), write it into the device (Ctrl+U) or export it for "
                               "the firmware (Ctrl+E); Restart (Ctrl+R) for the next sensor.")),
                    row, 1);
    grid->setRowStretch(row + 1, 1);
    return scrolling(content);
}

QWidget* HelpDialog::gatesPage()
{
    auto* content = new QWidget;
    auto* box = new QVBoxLayout(content);
    box->addWidget(wrapped(tr("A calibration passes when every gate does. Each row of the gate "
                              "table says the value, what it needs, and what to do when it "
                              "fails; point at a row for more.")));
    for (const GateInfo& g : gateCatalogue()) {
        auto* label = wrapped(QStringLiteral("<b>%1</b><br>%2<br>%3")
                                  .arg(g.label.toHtmlEscaped(), g.meaning.toHtmlEscaped(),
                                       tr("When it fails: %1").arg(g.remedy.toHtmlEscaped())));
        label->setObjectName(QStringLiteral("gate_%1").arg(g.name));
        m_gateLabels << label;
        box->addWidget(label);
    }
    box->addStretch(1);
    return scrolling(content);
}

QList<QPair<QString, QString>> HelpDialog::shortcutsOf(const QWidget* window)
{
    QList<const QAction*> actions;
    QSet<const QAction*> seen;
    if (const auto* bar = window ? window->findChild<QMenuBar*>() : nullptr)
        collect(bar->actions(), actions, seen);
    if (window) // an action with a shortcut that no menu holds (e.g. a toolbar's alone)
        collect(window->findChildren<QAction*>(), actions, seen);
    QList<QPair<QString, QString>> list;
    for (const QAction* a : actions) {
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        list.append({keys.join(QStringLiteral(", ")), plainText(a)});
    }
    return list;
}

QWidget* HelpDialog::shortcutsPage(const QWidget* window)
{
    const auto list = shortcutsOf(window);
    auto* table = new QTableWidget(static_cast<int>(list.size()), 2);
    table->setObjectName("shortcutTable");
    table->setHorizontalHeaderLabels({tr("keys"), tr("what it does")});
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setToolTip(tr("The window's keyboard shortcuts, as its menus have them"));
    for (int i = 0; i < list.size(); ++i) {
        table->setItem(i, 0, new QTableWidgetItem(list[i].first));
        table->setItem(i, 1, new QTableWidgetItem(list[i].second));
        m_shortcuts << QStringLiteral("%1  %2").arg(list[i].first, list[i].second);
    }
    return table;
}

QWidget* HelpDialog::aboutPage()
{
    const QString version = QStringLiteral(MAGBENCH_VERSION);
    const QString eigen = QStringLiteral("%1.%2.%3")
                              .arg(EIGEN_WORLD_VERSION)
                              .arg(EIGEN_MAJOR_VERSION)
                              .arg(EIGEN_MINOR_VERSION);
    const QString text =
        tr("<h3>MagBench %1</h3>"
           "<p>The magnetometer calibration workstation: guided collection, the paper's "
           "nine-parameter scalar fit with uncertainties, quality gates, certificates and "
           "firmware exports.</p>"
           "<p><b>Built with</b></p><ul>"
           "<li>Qt %2 — GNU LGPL version 3 (The Qt Company and contributors)</li>"
           "<li>Ceres Solver %3 — BSD 3-clause licence (Google)</li>"
           "<li>Eigen %4 — Mozilla Public License 2.0 (MPL2)</li>"
           "<li>GeographicLib — MIT licence (Charles Karney)</li>"
           "<li>World Magnetic Model (WMM2025) — public domain, by NOAA NCEI and the British "
           "Geological Survey (BGS)</li></ul>")
            .arg(version, QString::fromLatin1(qVersion()), QStringLiteral(CERES_VERSION_STRING),
                 eigen);
    m_about = wrapped(text);
    m_about->setObjectName("aboutText");
    m_about->setTextFormat(Qt::RichText);
    auto* content = new QWidget;
    auto* box = new QVBoxLayout(content);
    box->addWidget(m_about);
    box->addStretch(1);
    return scrolling(content);
}

int HelpDialog::pictureCount() const
{
    int n = 0;
    for (const StepPicture* p : findChildren<StepPicture*>())
        n += p->step() >= 0 ? 1 : 0;
    return n;
}

QString HelpDialog::gatesText() const
{
    QStringList lines;
    for (const QLabel* l : m_gateLabels)
        lines << l->text();
    return lines.join(QLatin1Char('\n'));
}

QString HelpDialog::aboutText() const
{
    return m_about->text();
}

} // namespace magbench
