// The window's layout, its actions, and the live view drawn 30 times a second.
#include "MainWindow.h"

#include "CloudView.h"
#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "HelpDialog.h"
#include "HistoryPanel.h"
#include "StatisticsPanel.h"
#include "LivePlot.h"
#include "PaperView.h"
#include "ResultPanel.h"
#include "VerdictBanner.h"

#include <QAction>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QProgressDialog>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

/// What the plots can show of the live stream (s); 0 is all of it.
constexpr double kSpans[] = {30.0, 300.0, 3600.0, 0.0};

} // namespace

MainWindow::MainWindow(BenchController& controller, QWidget* parent)
    : QMainWindow(parent), m_controller(controller), m_bench(BenchSettings::load()),
      m_connection(new ConnectionPanel), m_coverage(new CoveragePanel), m_gates(new GatesPanel),
      m_verdict(new VerdictBanner), m_verifyBanner(new VerdictBanner(true)),
      m_field(new LivePlot(tr("Total field |B|"), tr("nT"))),
      m_shake(new LivePlot(tr("Shake error per 1° of turn (the change of |B| the sensor's own "
                              "errors cause)"),
                           tr("nT"))),
      m_xyz(new LivePlot(tr("Raw x, y, z"), tr("nT"))),
      m_residuals(new LivePlot(tr("Residuals of the fit (|B| − reference)"), tr("samples"), nullptr,
                               tr("residual (nT)"))),
      m_fieldResidual(new LivePlot(tr("Corrected − reference"), QString(), nullptr, QString())),
      m_writer(new CalibrationWriter(controller.session(), this)), m_refresh(new QTimer(this))
{
    setWindowTitle(tr("MagBench — magnetometer calibration"));
    m_rawSeries = m_field->addSeries(tr("raw"), QColor(200, 80, 60));
    m_correctedSeries = m_field->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_referenceSeries = m_field->addSeries(tr("reference"), QColor(128, 128, 128));
    m_rawShake = m_shake->addSeries(tr("raw"), QColor(200, 80, 60));
    m_correctedShake = m_shake->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_x = m_xyz->addSeries(tr("x"), QColor(200, 60, 60));
    m_y = m_xyz->addSeries(tr("y"), QColor(60, 160, 60));
    m_z = m_xyz->addSeries(tr("z"), QColor(60, 90, 200));
    m_residualSeries = m_residuals->addSeries(tr("samples per bin"), QColor(40, 120, 200));
    m_field->setSeriesDashed(m_referenceSeries, true);
    m_fieldResidualZero = m_fieldResidual->addSeries(tr("reference"), QColor(128, 128, 128));
    m_fieldResidual->setSeriesDashed(m_fieldResidualZero, true);
    m_fieldResidualSeries = m_fieldResidual->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_fieldResidual->setLegendVisible(false);
    m_fieldResidual->setMinimumHeight(120);
    m_fieldResidual->setObjectName("fieldResidualPlot");
    // Fields in the display unit: the axes say which.
    m_field->setUnitAxis(Qt::Vertical, tr("|B|"));
    m_fieldResidual->setUnitAxis(Qt::Vertical, QString());
    m_shake->setUnitAxis(Qt::Vertical, QString());
    m_xyz->setUnitAxis(Qt::Vertical, tr("field"));
    m_residuals->setUnitAxis(Qt::Horizontal, tr("residual"));
    m_verdict->setObjectName("verdictBanner");
    m_verifyBanner->setObjectName("verifyBanner");
    m_verifyBanner->hide();
    connect(m_verifyBanner, &VerdictBanner::closeRequested, this, &MainWindow::closeVerification);

    // The left column: the verdict first, then where the samples come from, the guidance and
    // the gates. It scrolls on a small screen rather than squeezing its texts together.
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(6, 6, 6, 6);
    leftLayout->setSpacing(5);
    leftLayout->addWidget(m_verdict);
    leftLayout->addWidget(m_connection);
    m_benchLine = new QLabel;
    m_benchLine->setObjectName("benchLine");
    m_benchLine->setWordWrap(true);
    m_benchLine->setTextInteractionFlags(Qt::TextSelectableByMouse);
    leftLayout->addWidget(m_benchLine);
    leftLayout->addWidget(m_coverage, 1);
    leftLayout->addWidget(m_gates, 0);
    auto* plots = new QTabWidget;
    // Each tab's English title is kept with it: --tab finds a tab by it in any language.
    const auto addTab = [plots](QWidget* page, const char* title) {
        plots->tabBar()->setTabData(plots->addTab(page, tr(title)), QString::fromUtf8(title));
    };
    auto* live = new QWidget;
    auto* liveLayout = new QVBoxLayout(live);
    liveLayout->addWidget(m_field, 3);
    liveLayout->addWidget(m_fieldResidual, 2); // the residual at its own scale, under |B|
    liveLayout->addWidget(m_shake, 3);
    addTab(live, QT_TR_NOOP("Field and shake"));
    addTab(m_xyz, QT_TR_NOOP("Raw axes"));
    m_cloud = new CloudView;
    addTab(m_cloud, QT_TR_NOOP("3-D view"));
    addTab(m_residuals, QT_TR_NOOP("Residuals"));
    m_result = new ResultPanel;
    addTab(m_result, QT_TR_NOOP("Fit result"));
    m_historyPanel = new HistoryPanel(m_history);
    addTab(m_historyPanel, QT_TR_NOOP("History"));
    addTab(new StatisticsPanel(m_history), QT_TR_NOOP("Statistics")); // reads when first shown
    m_waiting = new QLabel;
    m_waiting->setObjectName("historyWaiting");
    m_waiting->hide();
    m_syncTimer = new QTimer(this);
    m_syncTimer->setInterval(30000); // what waits for a shared server is sent every 30 s
    connect(m_syncTimer, &QTimer::timeout, this, &MainWindow::syncHistory);
    openHistory(); // where the bench settings say, else in the user's data directory
    connect(m_historyPanel, &HistoryPanel::openRequested, this,
            [this](const CalibrationProfile& p) {
                verifyProfile(p, tr("the stored calibration of %1").arg(p.sensorId));
            });
    m_paper = new PaperView;
    addTab(m_paper, QT_TR_NOOP("The paper"));
    // How much time the plots show: the whole session is kept, so any span is at hand.
    m_span = new QComboBox;
    m_span->addItems({tr("Last 30 s"), tr("Last 5 min"), tr("Last hour"), tr("Everything")});
    m_span->setToolTip(tr("How much of the live stream the plots show"));
    m_span->setObjectName("plotSpan");
    plots->setCornerWidget(m_span, Qt::TopRightCorner);
    m_tabs = plots;
    connect(plots, &QTabWidget::currentChanged, this, &MainWindow::updatePlotChrome);
    setPlotSpan(QSettings().value("plots/span", kSpans[0]).toDouble());
    connect(m_span, &QComboBox::currentIndexChanged, this, [this](int i) {
        QSettings().setValue("plots/span", kSpans[i]);
        refresh();
    });
    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->addWidget(m_verifyBanner);
    rightLayout->addWidget(plots, 1);
    auto* split = new QSplitter;
    auto* leftScroll = new QScrollArea;
    leftScroll->setWidget(left);
    leftScroll->setWidgetResizable(true);
    leftScroll->setFrameShape(QFrame::NoFrame);
    leftScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    leftScroll->setMinimumWidth(left->sizeHint().width() + 16);
    split->addWidget(leftScroll);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    setCentralWidget(split);
    setMinimumSize(1024, 640);

    buildActions();
    buildViewMenu();
    m_busy = new QProgressBar;
    m_busy->setRange(0, 0); // busy: a fit runs in the background
    m_busy->setMaximumWidth(120);
    m_busy->setFormat(tr("fitting"));
    m_busy->hide();
    statusBar()->addPermanentWidget(m_busy);
    statusBar()->addPermanentWidget(m_waiting);
    connect(m_writer, &CalibrationWriter::progress, this,
            [this](const QString& m) { statusBar()->showMessage(m); });
    connect(m_writer, &CalibrationWriter::finished, this, [this](const WriteBackResult& r) {
        // The outcome goes in the banner, whole, with what the device echoed; only a write that
        // was not confirmed interrupts with a dialog too.
        m_controller.work().markWritten(m_controller.session().options().serial.port, r);
        statusBar()->showMessage(r.message);
        updateActions(); // Write to device again, at once
        updateVerdict();
        // (In line mode the panel says it, loud: a box would take the next scan's Enter.)
        if (!r.confirmed && !lineMode())
            QMessageBox::warning(this, tr("Calibration not confirmed"), r.message);
    });

    newVehicleLink(m_connection->compass()); // MainWindowVehicle.cpp: inert unless MAVLink
    connect(m_connection, &ConnectionPanel::compassChosen, this, &MainWindow::chooseCompass);
    connect(m_connection, &ConnectionPanel::simulateRequested, this, [this] { startSimulated(); });
    connect(m_connection, &ConnectionPanel::disconnectRequested, &m_controller,
            &BenchController::disconnectDevice);
    connect(m_connection, &ConnectionPanel::connectRequested, this, &MainWindow::connectTo);
    connect(&m_controller, &BenchController::sessionStarted, this, &MainWindow::clearSession);
    connect(&m_controller, &BenchController::stateChanged, this,
            [this](LinkState state, const QString& message) {
                // A recording's failure is said as long as its device session runs (a Restart
                // of the collection does not mend it); a new connection starts without it.
                if (m_controller.session().generation() != m_warningGeneration)
                    m_connection->setWarning(QString());
                QString said = message;
                if (state == LinkState::Failed &&
                    m_controller.session().link().failure() == LinkFailure::NoSuchPort &&
                    !m_controller.reconnectingNow())
                    said += QLatin1Char(' ') + tr("Pick a port from the list (Refresh updates "
                                                  "it), or type its path.");
                m_connection->setStatus(state, said);
                statusBar()->showMessage(said);
                updateLink();
            });
    connect(&m_controller, &BenchController::reconnecting, this, [this](const QString& message) {
        m_connection->setStatus(LinkState::Failed, message);
        statusBar()->showMessage(message);
        updateLink();
    });
    DeviceSession& session = m_controller.session();
    connect(&session, &DeviceSession::formatFoundChanged, this, [this] {
        m_connection->setStatus(LinkState::Open, QString());
        updateLink();
    });
    connect(&session, &DeviceSession::undecodable, this, [this](const QString& message) {
        m_connection->setStatus(LinkState::NoData, message);
        updateLink();
    });
    connect(&session, &DeviceSession::recordingFailed, this, [this](const QString& message) {
        // The samples stay in memory; only the file stopped. Said until the next session,
        // whatever the link says meanwhile.
        m_warningGeneration = m_controller.session().generation();
        m_connection->setWarning(
            tr("Recording stopped: %1. The samples are still collected here.").arg(message));
        statusBar()->showMessage(message);
    });
    connect(&session, &DeviceSession::probing, this, [this](const QString& message) {
        m_connection->setStatus(LinkState::Open, message);
        updateLink();
    });
    connect(&m_controller, &BenchController::fitUpdated, this, &MainWindow::showFit);
    connect(&m_controller, &BenchController::finished, this, &MainWindow::onPassed);
    connect(m_refresh, &QTimer::timeout, this, &MainWindow::refresh);
    m_refresh->start(33); // ~30 Hz, whatever the sample rate
    buildLineMode();

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    // What was remembered fits the screen it opens on now (a smaller one, or a bad value).
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
        const QSize room = screen->availableGeometry().size();
        if (width() > room.width() || height() > room.height())
            resize(defaultSize(room));
    }
    m_controller.setOptions(benchOptions());
    applySessionStore();
    updateBenchLine();
    clearSession();
    updatePlotChrome(); // the plots say what to do from the start
    statusBar()->showMessage(tr("Connect a magnetometer, or try the simulated one (Ctrl+M)."));
}

QSize MainWindow::defaultSize(const QSize& available)
{
    const QSize wanted(1280, 820), least(1024, 640);
    // The window manager's frame and title bar are outside the size given.
    const QSize room(available.width() - 16, available.height() - 40);
    return wanted.boundedTo(room).expandedTo(least);
}

MainWindow::~MainWindow()
{
    if (m_cancel)
        *m_cancel = true; // a running recording job stops at its next iteration
}

void MainWindow::setPlotSpan(double seconds)
{
    const auto* it = std::find(std::begin(kSpans), std::end(kSpans), seconds);
    m_span->setCurrentIndex(it == std::end(kSpans) ? 0 : static_cast<int>(it - std::begin(kSpans)));
}

double MainWindow::plotSpan() const
{
    return kSpans[m_span->currentIndex()];
}

void MainWindow::syncLiveTraces()
{
    const DeviceSession& session = m_controller.session();
    const auto& samples = session.samples();
    if (session.generation() != m_liveGeneration || session.sampleCount() < m_liveTaken) {
        m_live.clear();
        m_liveGeneration = session.generation();
        m_liveTaken = session.firstKept();
    }
    // Each sample as it comes, by its number since the start (the session keeps only the last).
    const std::size_t first = session.firstKept();
    for (m_liveTaken = std::max(m_liveTaken, first); m_liveTaken < session.sampleCount();
         ++m_liveTaken)
        m_live.append(samples[m_liveTaken - first].t, samples[m_liveTaken - first].sample.nt);
    // Live samples are in nT, as the profiles' and the fit's corrections are.
    const CalibrationResult* fit = currentResult();
    m_live.setCorrection(m_verify ? std::optional(m_verify->profile.correction)
                         : fit    ? std::optional(fit->fit.correction)
                                  : std::nullopt);
}

void MainWindow::refresh()
{
    m_busy->setVisible(m_controller.refitRunning() || m_job);
    if (shownRun()) { // a calibrated recording is on show, all of it
        const LiveTraces* traces = m_verify && m_verify->recording ? m_verify->recording.get()
                                                                   : work().recordingTraces().get();
        if (traces && !traces->empty()) {
            plot(*traces, traces->firstTime(), traces->lastTime(), plotReference());
            updateVerification(traces->firstTime(), traces->lastTime());
        } else {
            updateVerification(0.0, 0.0);
        }
    } else {
        m_coverage->show(m_controller.collection(), work().coverage(), m_controller.stopped());
        syncLiveTraces();
        m_live.advance(); // a new fit is drawn a step at a time over a long session
        if (!m_live.empty()) {
            const double span = plotSpan(), t1 = m_live.lastTime();
            const double t0 =
                span > 0.0 ? std::max(m_live.firstTime(), t1 - span) : m_live.firstTime();
            plot(m_live, t0, t1, plotReference());
            updateVerification(t0, t1);
        } else {
            if (m_field->hasPoints()) // a new session: nothing of the last one stays drawn
                for (LivePlot* p : {m_field, m_fieldResidual, m_shake, m_xyz})
                    p->clear();
            updateVerification(0.0, 0.0); // the banner says it waits for samples
        }
    }
    updateCloud();
    updatePlotChrome();
    updateVerdict();
    updateActions();
    updateLine();
}

bool MainWindow::showTab(const QString& title)
{
    auto* tabs = findChild<QTabWidget*>();
    for (int i = 0; tabs && i < tabs->count(); ++i) {
        if (tabs->tabText(i).compare(title, Qt::CaseInsensitive) == 0 ||
            tabs->tabBar()->tabData(i).toString().compare(title, Qt::CaseInsensitive) == 0) {
            tabs->setCurrentIndex(i);
            return true;
        }
    }
    return false;
}

QStringList MainWindow::tabTitles() const
{
    QStringList titles;
    if (auto* tabs = findChild<QTabWidget*>()) {
        for (int i = 0; i < tabs->count(); ++i)
            titles << tabs->tabText(i);
    }
    return titles;
}

} // namespace magbench
