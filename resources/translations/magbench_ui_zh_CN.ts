<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <source>given by the operator (bench settings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: not usable (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: none, fitted from the data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: %1 nT, WMM2025 at %2°, %3°, %4 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: %1 nT, given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · units: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>undetermined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, residual %1 nT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write this calibration into the device?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port: %1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected sensor: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no sensor id typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verdict: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is unusual:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write it only if you are sure it belongs in this device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the fit failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::BenchSettingsDialog</name>
    <message>
        <source>Bench settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted from the data (the field is not known; the absolute scale is then unknown)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A known value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The World Magnetic Model (WMM2025) at the bench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>µT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the day of each calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Altitude above the ellipsoid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Input units (text streams and recordings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto (guessed from the magnitude)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gauss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> nT per count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MotionCal, NXP Uni: and HMR2300 streams carry their own units.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sound when every gate passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No reference: the fit finds the field&apos;s magnitude itself; offsets and soft iron are found, the absolute scale is not</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field at the bench is known (a reference magnetometer, a survey): the fit is scaled to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field the World Magnetic Model gives at the bench&apos;s place and date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The known field magnitude at the bench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The unit of the known field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bench&apos;s latitude, degrees north (negative south)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bench&apos;s longitude, degrees east (negative west)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bench&apos;s height above the WGS84 ellipsoid, metres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The date the model is evaluated at</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluate the model on the day of each calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What one unit of a text stream or a recording is; auto guesses it from the magnitude of the samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many nT one count of the sensor is (its datasheet says)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Beep when every quality gate passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use these settings from the next session on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the settings as they were</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field&apos;s magnitude is fitted from each calibration&apos;s samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: %1 nT (%2 µT)%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::CloudView</name>
    <message>
        <source>Raw and corrected, side by side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corrected samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw: the samples as the sensor gives them, around the ellipsoid the fit found. Corrected: the same samples with the correction on show, on the sphere of the reference field: a good calibration puts them on it, centred. Both: side by side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to turn the view · R or Home resets it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The samples in 3-D. Drag with the mouse to turn them; R or Home brings the first view back. Blue: kept by the fit; orange: far from it (more than three times its rms); green ring: the sample now; red arrow: turn the sensor so that the field points there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a magnetometer or start the simulated one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kept (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>far from the fit (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turn next</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitted ellipsoid / sphere of the field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 samples shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The corrected samples appear with the first fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corrected: on the sphere of the field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw: around the fitted ellipsoid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw: around the fitted ellipsoid (centred on it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turn here</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::ConnectionPanel</name>
    <message>
        <source>SN %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port: %1
Description: %2
Manufacturer: %3
Serial number: %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>serial number on the sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor&apos;s serial number: the profile, the history and the certificate keep the calibration under it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Who calibrates: written on the profile and the certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The serial port of the magnetometer, with what the system says of it (description, manufacturer, serial number); any path (a pty, a symlink) can be typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The wire format the device speaks; auto recognises it from the first lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto tries the usual rates until the format is recognised</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto (detect)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Simulated magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the serial ports again (after plugging in an adapter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the port with this baud rate and format, and start collecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the built-in simulated magnetometer, to try the bench without a sensor (Ctrl+M)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the port (or stop waiting for it); the form comes back to connect elsewhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a port, or type its path (e.g. /dev/ttyUSB0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected to %1; Disconnect (Ctrl+D) to choose another port</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::CoveragePanel</name>
    <message>
        <source>coverage %p %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The share of the 100 equal-area cells of field directions that hold a sample; the fit needs 70 % by default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field directions seen so far, in the sensor&apos;s frame. Across: the heading about z (+x, +y, −x, −y); up and down: from +z (top) to −z (bottom). Each cell is the same share of the sphere.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a magnetometer to begin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>one sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1–%1 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>covered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: every gate passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the profile (Ctrl+S), or restart the collection (Ctrl+R) for another sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finished on request</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The collection stopped with the gates as they stand. Restart (Ctrl+R) to collect again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle: the collection is over, the sensor may rest · %1 of %2 samples kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turning %1°/s · jitter %2 nT · %3 of %4 samples kept%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How fast the field direction turns in the sensor (°/s; under %1°/s while a step says &quot;slowly&quot;, under %2°/s otherwise), how much |B| jumps between samples, and the samples kept: a sample is kept for the fit only when its direction is at least %3° from every one kept so far, so holding still or going over covered directions adds nothing. All samples are plotted and recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A recording, calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The corrected field directions of its %1 samples. Connect a device to collect live again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples, from a file: no motion to measure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A recording is on show: all of its samples were fitted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>turn here</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::ExportDialog</name>
    <message>
        <source>MotionCal / Adafruit calibration packet (.bin)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ArduPilot parameters (.param)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PX4 parameters (.params)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C header for your own firmware (.h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagBench profile (.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which of ArduPilot&apos;s compasses: 1 writes COMPASS_OFS_X …, 2 COMPASS_OFS2_X …, 3 COMPASS_OFS3_X …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which of PX4&apos;s magnetometer calibrations: n writes CAL_MAGn_XOFF …</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export for firmware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(1: COMPASS_OFS_…, 2: COMPASS_OFS2_…, 3: COMPASS_OFS3_…)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(n: CAL_MAGn_…; PX4 matches it to the sensor by CAL_MAGn_ID)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the folder and the name of the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file to write; the target&apos;s extension is added when none is typed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the file for the target chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which firmware or tool is the calibration for?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a MotionCal / Adafruit board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ArduPilot compass %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PX4 magnetometer %1 (CAL_MAG%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>your own firmware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagBench (the whole profile)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>send it to the board over its serial port, as MotionCal does (Teensy NXPMotionSense, Adafruit sensor calibration); Device → Write to device sends it to the board connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>load it in Mission Planner → Config → Full Parameter List (Load from file, then Write Params)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>load it in QGroundControl → Vehicle Setup → Parameters → Tools → Load from file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#include it in your firmware: magbench_apply() corrects each raw reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>open it in MagBench (File → Open profile to verify) or keep it with the sensor&apos;s records</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written %1 for %2; %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace the file?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 exists already. Replace it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (*.%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::GatesPanel</name>
    <message>
        <source>When it fails: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each quality gate of the fit: pass or FAIL, its value and what it needs. Point at a row for what it checks and what to do.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No fit yet: the gates appear once enough directions are covered.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● FAIL</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::HelpDialog</name>
    <message>
        <source>MagBench help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quick guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality gates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect the magnetometer (or start the simulated one), type the sensor&apos;s serial number, and turn the sensor as each step says. Samples are kept only when their field direction is new; the map fills as you turn, and the fit runs by itself. Keep away from iron, magnets and running electronics.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The step ends at %1 % coverage.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Done&lt;/b&gt;&lt;br&gt;When every quality gate passes the bench says PASS (and beeps, if the bench settings say so). Save the profile (Ctrl+S), write it into the device (Ctrl+U) or export it for the firmware (Ctrl+E); Restart (Ctrl+R) for the next sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A calibration passes when every gate does. Each row of the gate table says the value, what it needs, and what to do when it fails; point at a row for more.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When it fails: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what it does</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The window&apos;s keyboard shortcuts, as its menus have them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;MagBench %1&lt;/h3&gt;&lt;p&gt;The magnetometer calibration workstation: guided collection, the paper&apos;s nine-parameter scalar fit with uncertainties, quality gates, certificates and firmware exports.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Built with&lt;/b&gt;&lt;/p&gt;&lt;ul&gt;&lt;li&gt;Qt %2 — GNU LGPL version 3 (The Qt Company and contributors)&lt;/li&gt;&lt;li&gt;Ceres Solver %3 — BSD 3-clause licence (Google)&lt;/li&gt;&lt;li&gt;Eigen %4 — Mozilla Public License 2.0 (MPL2)&lt;/li&gt;&lt;li&gt;GeographicLib — MIT licence (Charles Karney)&lt;/li&gt;&lt;li&gt;World Magnetic Model (WMM2025) — public domain, by NOAA NCEI and the British Geological Survey (BGS)&lt;/li&gt;&lt;/ul&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::HistoryPanel</name>
    <message>
        <source>id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>date (UTC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rms (nT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>older</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>newer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>days since the first calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>+1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>−1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reload</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare the two selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open to verify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor whose calibrations are listed (by its serial number)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The parameter whose value over time the drift chart draws, with ±1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read the history again (another bench may have saved into it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select two calibrations (Ctrl+click) and compare their parameters; a change beyond 3σ is marked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply the selected calibration to what is on show, to verify the sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drift of</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select two calibrations to compare (Ctrl+click).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration saved yet: every saved profile lands here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration %1 against %2: a change beyond 3σ is marked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minutes since the first calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hours since the first calibration</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::LivePlot</name>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::MainWindow</name>
    <message>
        <source>Total field |B|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shake error per 1° of turn (the change of |B| the sensor&apos;s own errors cause)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw x, y, z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residuals of the fit (|B| − reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual (nT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corrected − reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagBench — magnetometer calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples per bin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|B|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field and shake</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw axes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3-D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration history: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the stored calibration of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last 30 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last 5 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last hour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Everything</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How much of the live stream the plots show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration not confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick a port from the list (Refresh updates it), or type its path.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording stopped: %1. The samples are still collected here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a magnetometer, or try the simulated one (Ctrl+M).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Certificate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export for firmware…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Write to device…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+U</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Finish now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Return</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Restart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Bench settings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open profile to verify…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Calibrate a recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+L</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the port chosen in the connection panel (Ctrl+K).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the port, or stop waiting for it (Ctrl+D).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Simulated magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+M</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quick guide</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About MagBench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration certificate of what is on show, as PDF (Ctrl+P).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the calibration for a firmware: MotionCal, ArduPilot, PX4, a C header or JSON (Ctrl+E).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the collection afresh, for another sensor or another try (Ctrl+R).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bench: reference field, units, gates, history, sound.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fitted |B| (no reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corrected − fitted |B|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fit failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live collection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS — %1, residual %2 nT over %3 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL — %1 (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not yet: %1 (fit of %2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration has no sensor id: type the sensor&apos;s serial number first (the history keeps calibrations by sensor, and two sensors under one name would look like drift).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1; calibration %2 of %3 in the history.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1, but not in the history: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the history is not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which sensor is this? Type its serial number for %1 (the history keeps calibrations by sensor).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not done: no sensor id.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Certificate written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, the simulated magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no calibration on show to write.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No device is connected: connect the magnetometer the calibration is for.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This device speaks %1, which cannot take a calibration over serial; use File → Export for firmware instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The device&apos;s format is not known yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A write is already under way.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no sensor id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this connection&apos;s live session (sensor %1), model %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the recording %1 (sensor %2), model %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>It is the calibration of a recording (%1), not of the sensor connected now: a recording is often of another sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the profile %1 (sensor %2, %3), model %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>It is the stored calibration of sensor %1, but the connected sensor is %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not named</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its verdict is FAIL: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write to device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not exported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the firmware file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export a FAIL calibration?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This calibration did not pass: %1.

A firmware file of it puts a failed calibration into a device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no calibration yet: collect until the gates appear.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The profile on show is saved already.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a FAIL calibration?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This calibration did not pass: %1.

Saved, it goes into the history marked FAIL.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save calibration profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profiles (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is saved; type the next sensor&apos;s id (the sensor id is cleared).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording is put away: back to the live view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restarted: a new collection from nothing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A recording is on show: connect a device to collect.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Too little to fit yet: keep turning until at least 20 samples are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finished: every gate passes. Save the profile (Ctrl+S).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finished on request: the gates as they stand. Save the profile (Ctrl+S) or restart (Ctrl+R).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings (*.csv *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrating a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording calibrated: %1 samples, %2. Save the profile (Ctrl+S); Restart or connect a device to go back to the live view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open calibration profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a usable profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verifying with %1 (sensor %2): the corrected traces show the profile&apos;s correction until the banner is closed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification closed: the corrected traces show the %1 again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording&apos;s fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>live fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected (profile of %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected (the recording&apos;s fit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected (live fit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verifying</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (sensor %2): applying it to the recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the profile&apos;s own reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (sensor %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: waiting for samples to apply it to.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: applying it to the samples so far…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: rms %2 nT against %3 nT (%4) — %5 (needs ≤ %6 nT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A recording, calibrated — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, residual %2 nT over %3 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, residual %2 nT over %3 samples. Save the profile next.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was fitted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restart (Ctrl+R) to collect again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 samples kept so far are on show; connect to start a new collection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · coverage %2 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated magnetometer on %1 · %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>starting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to save yet: collect until the gates appear.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The profile on show is saved already; close the verification to save the live fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the calibration on show as a profile (Ctrl+S).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the calibration on show into the device on %1; asks first (Ctrl+U).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit what is collected and stop, the gates as they stand (Ctrl+Return).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is being collected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every gate passes: save the profile (Ctrl+S).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bench settings not taken</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bench settings saved: %1. They apply from the next session (Restart, connect or open a recording).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This recording was fitted to %1 nT (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This recording was fitted without a reference (absolute scale unknown).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: %1 nT, the simulator&apos;s (this session only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bench&apos;s own settings, for the other sources: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(this session was started with another reference: Restart to use it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The unit fields are shown in; files and profiles stay in nT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show fields in %1 (1 %1 = %2 nT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect a magnetometer or start the simulated one (Device → Simulated magnetometer, Ctrl+M).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected: waiting for the first samples…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The corrected field less the reference shows here after the first fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The residuals of the fit show here after the first fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw: up to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw (no pairs of samples a 1° turn apart yet)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>: up to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, %1× smaller</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::PaperView</name>
    <message>
        <source>The paper&apos;s sweep: total field, φ = 1° … 361°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ (degrees)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shake error at 1° steps (adjacent |ΔB|)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MagBench</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw |Y|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected, Table-1 estimates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::ResultPanel</name>
    <message>
        <source>hard iron only (an offset per axis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an offset and a sensitivity per axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s nine parameters: an offset and a sensitivity per axis, and the three angles by which the axes are not square</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a full soft-iron matrix and an offset per axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>meaning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Details: model ladder, BIC, correlations, identifiability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide how the model was chosen and how far each parameter can be trusted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each parameter of the chosen model with its one-standard-deviation uncertainty (1σ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every model fitted to the same samples, simplest first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How strongly each pair of parameters trades off (±1: the data cannot tell them apart)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model ladder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correlations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How strongly two parameters trade off against each other: ±1 means the samples cannot tell them apart, 0 that each is found on its own. Amber above 0.5, red above 0.9.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Identifiability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whether the orientations covered determine every parameter: the rank counts the parameters the samples fix independently, and a large correlation or σ says one is barely told apart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PASS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: this calibration is good to use.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: do not use this calibration yet — %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the verdict is FAIL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hard-iron offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1, y %2, z %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sensor&apos;s own constant field (magnets, magnetised steel near it), subtracted from every reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soft-iron matrix</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>multiplies each reading after the offset: it evens out the axes&apos; sensitivities and squares up their angles (1 on the diagonal and 0 elsewhere would change nothing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the strength of the Earth&apos;s field at the bench; the corrected readings have this magnitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumed: no reference field was given, so the corrected readings are round but their absolute scale is not known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>how far the corrected readings stray from a perfect sphere (root mean square), %1 % of the field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>of the directions around the sensor were reached by the readings (%1 % needed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>of the directions around the sensor were reached by the readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s nine parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>α, β, γ: the angles by which the axes are not square; kx, ky, kz: each axis&apos;s sensitivity (1 is exact); Qx, Qy, Qz: each axis&apos;s offset in nT. The 1σ column is the uncertainty (one standard deviation), in the same unit family: arcseconds (″) for the angles, parts per million for the sensitivities.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The parameters of the %1 model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each parameter with its uncertainty (1σ, one standard deviation) in the same unit family; offsets in nT.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>undetermined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>± %1 (poorly determined)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>± %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each model fitted to the same samples, simplest first. rms: the residual left. Held out: each orientation region predicted by the fit without it, which catches a model that only follows the noise. BIC (Bayesian information criterion) weighs the residual against the number of parameters: the lowest is the best trade-off. Plausible: the model&apos;s field, offset and matrix pass their gates. %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rms (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held out (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BIC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plausible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  ← recommended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No fit yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Collect samples (or calibrate a recording) and the calibration shows here.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::StepPicture</name>
    <message>
        <source>Picture of step %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::VerdictBanner</name>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put the verified profile away: back to the live fit</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
