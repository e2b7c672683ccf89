<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>magbench::BenchController</name>
    <message>
        <source>%1 Reconnecting to %2 (attempt %3): the %4 samples so far are kept. Disconnect to stop waiting.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the simulated magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the simulated magnetometer&apos;s own field</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped waiting for the port.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::CalibrationWriter</name>
    <message>
        <source>Writing the calibration (attempt %1 of %2)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration could not be sent: the port is not open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration could not be sent: the port does not take data.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confirmed: the device echoed the calibration (largest difference %1, within its printed decimals) on attempt %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the echo differs: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no Cal1/Cal2 echo within %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not confirmed after %1 attempts: %2. The device may not run NXPMotionSense/Adafruit calibration firmware, or the line is noisy.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>magbench::DeviceSession</name>
    <message>
        <source>%1 baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>finding the baud rate: trying %1 (%2 of %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at %2, no sample yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>detecting the format at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none decode as %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in no format MagBench knows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bytes arrive (%1 B/s at %2 baud) but %3 — check the baud rate and the format.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (guessed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>units taken as nT (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every rate from 9 600 to 921 600 baud was tried; MagBench tries them again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At %1 baud nothing decodes; trying %2 baud (%3 of %4).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
