#pragma once

#include "MainWindow.h"

/// The window as a bench benchmark runs it: offscreen at 1280×820, the simulated magnetometer
/// streaming at `rateHz` into a fit against a known 50 000 nT, the plots showing `spanSeconds`.
struct StreamingBench
{
    static magbench::CollectionOptions options()
    {
        magbench::CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        return o;
    }

    StreamingBench(double rateHz, double spanSeconds) : controller(options()), window(controller)
    {
        window.resize(1280, 820);
        window.show();
        window.setPlotSpan(spanSeconds);
        window.startSimulated(rateHz);
    }

    magbench::BenchController controller;
    magbench::MainWindow window;
};
