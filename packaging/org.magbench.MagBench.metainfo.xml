<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright 2026 The MagBench developers -->
<component type="desktop-application">
  <id>org.magbench.MagBench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>MagBench</name>
  <name xml:lang="zh-CN">MagBench 磁强计校准</name>
  <summary>Calibrate triaxial magnetometers and correct their shake error</summary>
  <summary xml:lang="zh-CN">校准三轴磁强计并校正其晃动误差</summary>
  <developer_name>The MagBench developers</developer_name>
  <developer_name xml:lang="zh-CN">MagBench 开发者</developer_name>
  <description>
    <p>
      MagBench is a calibration workstation for triaxial magnetometers. It models a sensor's
      output with sensitivity, non-orthogonality and zero offset errors, shows how those errors
      turn the sensor's own shaking into spurious field changes (the shake error), and corrects
      them with parameters found by nonlinear fitting.
    </p>
    <p xml:lang="zh-CN">
      MagBench 是三轴磁强计的校准工作站。它以灵敏度误差、三轴非正交误差和零偏误差建立传感器的误差模型，
      说明这些误差如何把传感器自身的晃动变成虚假的磁场变化（晃动误差），并用非线性曲线拟合得到的估计参数加以校正。
    </p>
    <p>With MagBench you can:</p>
    <p xml:lang="zh-CN">使用 MagBench 可以：</p>
    <ul>
      <li>connect a magnetometer over a serial port, or the built-in simulated one</li>
      <li xml:lang="zh-CN">通过串口连接磁强计，或使用内置的模拟磁强计</li>
      <li>be guided through the rotations until the orientations cover the sphere</li>
      <li xml:lang="zh-CN">在引导采集下完成各个转动步骤，直到姿态覆盖整个球面</li>
      <li>watch the raw and corrected field magnitude and the shake error live</li>
      <li xml:lang="zh-CN">实时查看原始和校正后的磁场强度以及晃动误差</li>
      <li>fit the model ladder with uncertainties and pass/fail quality gates</li>
      <li xml:lang="zh-CN">拟合模型阶梯，给出不确定度和通过/未通过的质量门限</li>
      <li>save calibration profiles in a history database, write them into the device or export them for its firmware</li>
      <li xml:lang="zh-CN">把校准配置文件保存到校准历史数据库，写入设备或导出给设备固件</li>
      <li>print a calibration certificate</li>
      <li xml:lang="zh-CN">打印校准证书</li>
    </ul>
    <p>
      The reference field can be given, fitted from the data or computed from the World Magnetic
      Model 2025, which is included. The command line program magbench-cli does the same jobs
      without a window.
    </p>
    <p xml:lang="zh-CN">
      参考磁场可以直接给出、由数据拟合，或由随附的世界地磁模型 (WMM) 2025 计算。命令行程序 magbench-cli
      无需窗口即可完成同样的工作。
    </p>
  </description>
  <launchable type="desktop-id">org.magbench.MagBench.desktop</launchable>
  <icon type="stock">org.magbench.MagBench</icon>
  <categories>
    <category>Science</category>
    <category>Physics</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>magnetometer</keyword>
    <keyword>calibration</keyword>
    <keyword>compass</keyword>
    <keyword>shake error</keyword>
    <keyword>ellipsoid fitting</keyword>
    <keyword xml:lang="zh-CN">磁强计</keyword>
    <keyword xml:lang="zh-CN">校准</keyword>
    <keyword xml:lang="zh-CN">晃动误差</keyword>
    <keyword xml:lang="zh-CN">椭球拟合</keyword>
  </keywords>
  <provides>
    <binary>magbench</binary>
    <binary>magbench-cli</binary>
  </provides>
  <requires>
    <display_length compare="ge">1024</display_length>
  </requires>
  <recommends>
    <control>pointing</control>
    <control>keyboard</control>
  </recommends>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-21">
      <description>
        <p>The first release.</p>
        <p xml:lang="zh-CN">首个版本。</p>
      </description>
    </release>
  </releases>
</component>
