#include "GuiTestSupport.h"

#include "CertificatePlots.h"
#include "CoveragePanel.h"
#include "LivePlot.h"
#include "MainWindow.h"

#include <QAction>
#include <QGraphicsView>
#include <QComboBox>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QSettings>
#include <QTabWidget>
#include <QTest>

#include <cmath>

using namespace magbench;
using namespace guitest;

namespace {

/// The texts Qt Charts drew in a plot's scene (tick labels, titles).
QStringList drawnTexts(LivePlot* plot)
{
    QStringList out;
    auto* view = plot->findChild<QGraphicsView*>();
    for (QGraphicsItem* item : view->scene()->items()) {
        if (auto* t = dynamic_cast<QGraphicsTextItem*>(item); t && t->isVisible())
            out << t->toPlainText();
    }
    return out;
}

} // namespace

class TestGuiPlots : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestPlots");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }
    void init() { freshSettings(); }

    void debugTicks()
    {
        LivePlot p("t", "y");
        const int s = p.addSeries("a", Qt::red);
        p.resize(600, 300);
        p.show();
        p.setXRange(0, 8);
        p.setPoints(s, {{0, 52637.6}, {8, 52641.3}});
        QTest::qWait(100);
        qDebug() << drawnTexts(&p);
        for (int i = 0; i < 30; ++i) {
            p.setXRange(0, 1 + i);
            p.setPoints(s, {{0, 52637.6}, {1.0 + i, 52641.3 + i * 100}});
            QTest::qWait(35);
        }
        for (double v : p.xTicks())
            qDebug() << "x" << v;
        for (double v : p.yTicks())
            qDebug() << "y" << v;
        qDebug() << drawnTexts(&p);
        p.grab().save("/tmp/shots-plots/dbg.png");
    }

    void debugWindow()
    {
        Bench b({1024, 640});
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(b.window.fieldPlot()->pointCount(0) > 10, 10000);
        QTest::qWait(3000);
        LivePlot* f = b.window.fieldPlot();
        qDebug() << f->xMin() << f->xMax() << f->xTicks().size() << f->yMin() << f->yMax()
                 << f->yTicks().size() << f->width() << f->height();
        qDebug() << drawnTexts(f);
        b.window.grab().save("/tmp/shots-plots/dbgw.png");
        b.window.showTab("Raw axes");
        QTest::qWait(500);
        qDebug() << "axes" << drawnTexts(b.window.axesPlot());
        b.window.grab().save("/tmp/shots-plots/dbgw2.png");
        b.window.showTab("Field and shake");
        b.window.restart();
        for (int i = 0; i < 20; ++i) {
            QTest::qWait(200);
            qDebug() << f->xMin() << f->xMax() << f->xTicks().size() << drawnTexts(f).size() << drawnTexts(f).mid(3, 5);
        }
    }
};

QTEST_MAIN(TestGuiPlots)
#include "tst_gui_plots.moc"
