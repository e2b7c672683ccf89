<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <source>Reference: not usable (%1)</source>
        <translation>参考磁场：不可用（%1）</translation>
    </message>
    <message>
        <source>Reference: none, fitted from the data</source>
        <translation>参考磁场：无，由数据拟合</translation>
    </message>
    <message>
        <source>Reference: %1 nT, WMM2025 at %2°, %3°, %4 m</source>
        <translation>参考磁场：%1 nT，WMM2025，位于 %2°、%3°、%4 m</translation>
    </message>
    <message>
        <source>Reference: %1 nT, given</source>
        <translation>参考磁场：%1 nT，给定值</translation>
    </message>
    <message>
        <source>%1 · units: %2</source>
        <translation>%1 · 单位：%2</translation>
    </message>
    <message>
        <source>undetermined</source>
        <translation>无法确定</translation>
    </message>
    <message>
        <source>, residual %1 nT</source>
        <translation>，残差 %1 nT</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>Write this calibration into the device?</source>
        <translation>将此校准写入设备吗？</translation>
    </message>
    <message>
        <source>Port: %1 — %2</source>
        <translation>串口：%1 — %2</translation>
    </message>
    <message>
        <source>Connected sensor: %1</source>
        <translation>已连接的传感器：%1</translation>
    </message>
    <message>
        <source>no sensor id typed</source>
        <translation>未输入传感器编号</translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>校准：%1</translation>
    </message>
    <message>
        <source>Verdict: %1</source>
        <translation>结论：%1</translation>
    </message>
    <message>
        <source>This is unusual:</source>
        <translation>此操作不同寻常：</translation>
    </message>
    <message>
        <source>Write it only if you are sure it belongs in this device.</source>
        <translation>只有确定它属于此设备时才写入。</translation>
    </message>
    <message>
        <source>the fit failed: %1</source>
        <translation>拟合失败：%1</translation>
    </message>
    <message>
        <source>%1.</source>
        <translation>%1。</translation>
    </message>
    <message>
        <source>; </source>
        <translation>；</translation>
    </message>
    <message>
        <source> %1.</source>
        <translation>%1。</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>The device holds now: not echoed yet (it is read before writing; a device that holds this calibration already is not written again).</source>
        <translation>设备当前保存的校准：尚未回显（写入前会先读取；已保存此校准的设备不会被再次写入）。</translation>
    </message>
    <message>
        <source>The device holds now: %1. It is replaced.</source>
        <translation>设备当前保存的校准：%1。它将被替换。</translation>
    </message>
    <message>
        <source>%1 %2%3 is outside %4 to %5%3</source>
        <translation>%1 %2%3 超出 %4 至 %5%3 的范围</translation>
    </message>
    <message>
        <source>latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>altitude</source>
        <translation>高度</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 米</translation>
    </message>
    <message>
        <source>a known field of %1 nT is outside the field-magnitude gate&apos;s %2 to %3 nT: every calibration to it would fail</source>
        <translation>已知磁场 %1 nT 超出磁场大小门限的 %2 至 %3 nT：以它为参考的每次校准都会不通过</translation>
    </message>
    <message>
        <source>the sessions folder&apos;s limit must not be negative</source>
        <translation>会话文件夹的上限不能为负数</translation>
    </message>
    <message>
        <source> Record the sensor again so that: %1.</source>
        <translation> 请重新记录该传感器，使其：%1。</translation>
    </message>
</context>
<context>
    <name>magbench::BenchSettingsDialog</name>
    <message>
        <source>Bench settings</source>
        <translation>校准台设置</translation>
    </message>
    <message>
        <source>Fitted from the data (the field is not known; the absolute scale is then unknown)</source>
        <translation>由数据拟合（磁场未知，绝对标度也就未知）</translation>
    </message>
    <message>
        <source>A known value</source>
        <translation>已知值</translation>
    </message>
    <message>
        <source>The World Magnetic Model (WMM2025) at the bench</source>
        <translation>校准台所在地的世界地磁模型（WMM2025）</translation>
    </message>
    <message>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <source>µT</source>
        <translation>µT</translation>
    </message>
    <message>
        <source> °N</source>
        <translation> °N</translation>
    </message>
    <message>
        <source> °E</source>
        <translation> °E</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>the day of each calibration</source>
        <translation>每次校准的当天</translation>
    </message>
    <message>
        <source>Reference field</source>
        <translation>参考磁场</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>Altitude above the ellipsoid</source>
        <translation>椭球高度</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Input units (text streams and recordings)</source>
        <translation>输入单位（文本数据流和记录）</translation>
    </message>
    <message>
        <source>auto (guessed from the magnitude)</source>
        <translation>自动（根据量值推测）</translation>
    </message>
    <message>
        <source>gauss</source>
        <translation>高斯 (gauss)</translation>
    </message>
    <message>
        <source>counts</source>
        <translation>计数 (counts)</translation>
    </message>
    <message>
        <source> nT per count</source>
        <translation> nT/计数</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>MotionCal, NXP Uni: and HMR2300 streams carry their own units.</source>
        <translation>MotionCal、NXP Uni: 和 HMR2300 数据流自带单位。</translation>
    </message>
    <message>
        <source>Sound when every gate passes</source>
        <translation>全部质量门限通过时发出提示音</translation>
    </message>
    <message>
        <source>No reference: the fit finds the field&apos;s magnitude itself; offsets and soft iron are found, the absolute scale is not</source>
        <translation>无参考磁场：由拟合自行求出磁场强度；可求得零偏和软磁参数，但求不出绝对标度</translation>
    </message>
    <message>
        <source>The field at the bench is known (a reference magnetometer, a survey): the fit is scaled to it</source>
        <translation>校准台处的磁场已知（来自参考磁强计或测量）：拟合按它定标</translation>
    </message>
    <message>
        <source>The field the World Magnetic Model gives at the bench&apos;s place and date</source>
        <translation>世界地磁模型在校准台所在地点和日期给出的磁场</translation>
    </message>
    <message>
        <source>The known field magnitude at the bench</source>
        <translation>校准台处已知的磁场强度</translation>
    </message>
    <message>
        <source>The unit of the known field</source>
        <translation>已知磁场的单位</translation>
    </message>
    <message>
        <source>The bench&apos;s latitude, degrees north (negative south)</source>
        <translation>校准台的纬度，单位为度，北纬为正（南纬为负）</translation>
    </message>
    <message>
        <source>The bench&apos;s longitude, degrees east (negative west)</source>
        <translation>校准台的经度，单位为度，东经为正（西经为负）</translation>
    </message>
    <message>
        <source>The bench&apos;s height above the WGS84 ellipsoid, metres</source>
        <translation>校准台在 WGS84 椭球面以上的高度，单位为米</translation>
    </message>
    <message>
        <source>The date the model is evaluated at</source>
        <translation>计算模型所用的日期</translation>
    </message>
    <message>
        <source>Evaluate the model on the day of each calibration</source>
        <translation>按每次校准的当天计算模型</translation>
    </message>
    <message>
        <source>What one unit of a text stream or a recording is; auto guesses it from the magnitude of the samples</source>
        <translation>文本数据流或记录中一个单位代表多少；“自动”根据样本的量值推测</translation>
    </message>
    <message>
        <source>How many nT one count of the sensor is (its datasheet says)</source>
        <translation>传感器的一个计数相当于多少 nT（见其数据手册）</translation>
    </message>
    <message>
        <source>Beep when every quality gate passes</source>
        <translation>全部质量门限通过时发出提示音</translation>
    </message>
    <message>
        <source>Use these settings from the next session on</source>
        <translation>从下一次会话起使用这些设置</translation>
    </message>
    <message>
        <source>Keep the settings as they were</source>
        <translation>保持原来的设置</translation>
    </message>
    <message>
        <source>Cannot be used: %1</source>
        <translation>无法使用：%1</translation>
    </message>
    <message>
        <source>The field&apos;s magnitude is fitted from each calibration&apos;s samples.</source>
        <translation>磁场强度由每次校准的样本拟合得出。</translation>
    </message>
    <message>
        <source>Reference: %1 nT (%2 µT)%3</source>
        <translation>参考磁场：%1 nT（%2 µT）%3</translation>
    </message>
    <message>
        <source> — %1</source>
        <translation> — %1</translation>
    </message>
    <message>
        <source>Sessions kept (every live session&apos;s raw data)</source>
        <translation>保存的会话（每次实时会话的原始数据）</translation>
    </message>
    <message>
        <source>The folder each live session&apos;s samples and bytes are written to as they arrive</source>
        <translation>每次实时会话的样本和字节在到达时写入的文件夹</translation>
    </message>
    <message>
        <source> MB</source>
        <translation> MB</translation>
    </message>
    <message>
        <source>no limit</source>
        <translation>无上限</translation>
    </message>
    <message>
        <source>Past this, the oldest saved sessions are removed; an unsaved one never is</source>
        <translation>超过此值时，删除最早的已保存会话；未保存的会话永远不会被删除</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <source>At most</source>
        <translation>最多</translation>
    </message>
    <message>
        <source>Line mode: at every PASS</source>
        <translation>流水线模式：每次通过时</translation>
    </message>
    <message>
        <source>The folder each sensor&apos;s profile is saved in, as SENSOR_DATE.json (never over another: _2, _3, …)</source>
        <translation>每个传感器的校准配置文件保存到此文件夹，文件名为 SENSOR_DATE.json（不覆盖已有文件：依次加 _2、_3、…）</translation>
    </message>
    <message>
        <source>Save its certificate (PDF)</source>
        <translation>同时保存校准证书 (PDF)</translation>
    </message>
    <message>
        <source>Each PASS&apos;s calibration certificate, as PDF, named as its profile</source>
        <translation>每次通过的校准证书，PDF 格式，与其校准配置文件同名</translation>
    </message>
    <message>
        <source>beside the profile</source>
        <translation>与校准配置文件在同一文件夹</translation>
    </message>
    <message>
        <source>The folder the certificates go to; empty: beside the profiles</source>
        <translation>校准证书存放的文件夹；留空则与校准配置文件放在同一文件夹</translation>
    </message>
    <message>
        <source>Write it into the device (confirmed by the device&apos;s echo)</source>
        <translation>写入设备（由设备回显确认）</translation>
    </message>
    <message>
        <source>The calibration goes into the connected device at once; the panel says whether the device&apos;s echo confirmed it</source>
        <translation>校准立即写入已连接的设备；面板会显示设备回显是否已确认</translation>
    </message>
    <message>
        <source>Profiles folder</source>
        <translation>校准配置文件的文件夹</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>校准证书</translation>
    </message>
    <message>
        <source>Simple: PASS when the residual is within its limit. Guarded: PASS only when the residual plus its expanded uncertainty U is within it. The certificate states the rule and the residual&apos;s uncertainty budget.</source>
        <translation>简单接受：残差在限值以内即为通过。保护带接受：残差加上其扩展不确定度 U 仍在限值以内才为通过。校准证书会注明所用规则及残差的不确定度预算。</translation>
    </message>
    <message>
        <source>Decision rule</source>
        <translation>判定规则</translation>
    </message>
    <message>
        <source>Sensor type (the gates follow from its datasheet)</source>
        <translation>传感器型号（质量门限取自其数据手册）</translation>
    </message>
    <message>
        <source>Not given: generic gates</source>
        <translation>未指定：通用质量门限</translation>
    </message>
    <message>
        <source>The largest offset a quarter of its range, the residual five times its noise, the field within its range (docs/sensor-types.md)</source>
        <translation>最大零偏为量程的四分之一，残差为其噪声的五倍，磁场在量程之内（docs/sensor-types.md）</translation>
    </message>
    <message>
        <source>The full-scale range of a sensor whose range is yours (a fluxgate)</source>
        <translation>量程由您给定的传感器（如磁通门磁强计）的满量程</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>量程</translation>
    </message>
    <message>
        <source>A %1 needs its range: give it under the sensor type.</source>
        <translation>%1 需要给出量程：请在传感器型号下方填写。</translation>
    </message>
    <message>
        <source>MagBench&apos;s own system id in its HEARTBEAT as a ground station on a flight controller&apos;s MAVLink link (255 as ground stations use; another if one is on the link)</source>
        <translation>MagBench 作为地面站在飞控 MAVLink 链路上发送的 HEARTBEAT 中使用的系统 ID（地面站通常用 255；链路上已有地面站时换一个）</translation>
    </message>
    <message>
        <source>MAVLink system id</source>
        <translation>MAVLink 系统 ID</translation>
    </message>
</context>
<context>
    <name>magbench::CloudView</name>
    <message>
        <source>Raw and corrected, side by side</source>
        <translation>原始与校正后并排显示</translation>
    </message>
    <message>
        <source>Raw samples</source>
        <translation>原始样本</translation>
    </message>
    <message>
        <source>Corrected samples</source>
        <translation>校正后样本</translation>
    </message>
    <message>
        <source>Raw: the samples as the sensor gives them, around the ellipsoid the fit found. Corrected: the same samples with the correction on show, on the sphere of the reference field: a good calibration puts them on it, centred. Both: side by side.</source>
        <translation>原始：传感器给出的样本，以及拟合得到的椭球。校正后：同一批样本经当前显示的校正后，落在参考磁场的球面上：好的校准使它们居中落在球面上。并排：两者同时显示。</translation>
    </message>
    <message>
        <source>Drag to turn the view · R or Home resets it</source>
        <translation>拖动以旋转视图 · 按 R 或 Home 复位</translation>
    </message>
    <message>
        <source>The samples in 3-D. Drag with the mouse to turn them; R or Home brings the first view back. Blue: kept by the fit; orange: far from it (more than three times its rms); green ring: the sample now; red arrow: turn the sensor so that the field points there.</source>
        <translation>三维显示的样本。用鼠标拖动可旋转；按 R 或 Home 回到初始视图。蓝色：拟合保留的样本；橙色：远离拟合（超过其 RMS 的三倍）；绿圈：当前样本；红色箭头：转动传感器，使磁场指向该方向。</translation>
    </message>
    <message>
        <source>Connect a magnetometer or start the simulated one</source>
        <translation>请连接磁强计，或启动模拟磁强计</translation>
    </message>
    <message>
        <source>kept (%1)</source>
        <translation>保留（%1）</translation>
    </message>
    <message>
        <source>far from the fit (%1)</source>
        <translation>远离拟合（%1）</translation>
    </message>
    <message>
        <source>now</source>
        <translation>当前</translation>
    </message>
    <message>
        <source>turn next</source>
        <translation>下一步转向</translation>
    </message>
    <message>
        <source>fitted ellipsoid / sphere of the field</source>
        <translation>拟合椭球 / 磁场球面</translation>
    </message>
    <message>
        <source>%1 of %2 samples shown</source>
        <translation>显示 %1 / %2 个样本</translation>
    </message>
    <message>
        <source>The corrected samples appear with the first fit.</source>
        <translation>首次拟合后显示校正后的样本。</translation>
    </message>
    <message>
        <source>Corrected: on the sphere of the field</source>
        <translation>校正后：位于磁场球面上</translation>
    </message>
    <message>
        <source>Raw: around the fitted ellipsoid</source>
        <translation>原始：拟合椭球周围</translation>
    </message>
    <message>
        <source>Raw: around the fitted ellipsoid (centred on it)</source>
        <translation>原始：拟合椭球周围（以其为中心）</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>零偏</translation>
    </message>
    <message>
        <source>turn here</source>
        <translation>转向这里</translation>
    </message>
    <message>
        <source>%1 µT</source>
        <translation>%1 µT</translation>
    </message>
    <message>
        <source>%1 nT</source>
        <translation>%1 nT</translation>
    </message>
</context>
<context>
    <name>magbench::ConnectionPanel</name>
    <message>
        <source>SN %1</source>
        <translation>序列号 %1</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未提供</translation>
    </message>
    <message>
        <source>Port: %1
Description: %2
Manufacturer: %3
Serial number: %4</source>
        <translation>串口：%1
描述：%2
制造商：%3
序列号：%4</translation>
    </message>
    <message>
        <source>serial number on the sensor</source>
        <translation>传感器上的序列号</translation>
    </message>
    <message>
        <source>The sensor&apos;s serial number: the profile, the history and the certificate keep the calibration under it</source>
        <translation>传感器的序列号：校准配置文件、校准历史和校准证书都按它保存校准</translation>
    </message>
    <message>
        <source>Who calibrates: written on the profile and the certificate</source>
        <translation>校准人：写在校准配置文件和校准证书上</translation>
    </message>
    <message>
        <source>The serial port of the magnetometer, with what the system says of it (description, manufacturer, serial number); any path (a pty, a symlink) can be typed</source>
        <translation>磁强计的串口，附系统提供的信息（描述、制造商、序列号）；也可以输入任意路径（pty、符号链接）</translation>
    </message>
    <message>
        <source>The wire format the device speaks; auto recognises it from the first lines</source>
        <translation>设备使用的数据格式；“自动”根据最初几行识别</translation>
    </message>
    <message>
        <source>your name</source>
        <translation>您的姓名</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>auto tries the usual rates until the format is recognised</source>
        <translation>“自动”依次尝试常用波特率，直到识别出格式</translation>
    </message>
    <message>
        <source>auto (detect)</source>
        <translation>自动（检测）</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>连接(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Simulated magnetometer</source>
        <translation>模拟磁强计(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>断开(&amp;D)</translation>
    </message>
    <message>
        <source>List the serial ports again (after plugging in an adapter)</source>
        <translation>重新列出串口（插入适配器之后）</translation>
    </message>
    <message>
        <source>Open the port with this baud rate and format, and start collecting</source>
        <translation>以此波特率和格式打开串口，并开始采集</translation>
    </message>
    <message>
        <source>Start the built-in simulated magnetometer, to try the bench without a sensor (Ctrl+M)</source>
        <translation>启动内置的模拟磁强计，无需传感器即可试用校准台（Ctrl+M）</translation>
    </message>
    <message>
        <source>Close the port (or stop waiting for it); the form comes back to connect elsewhere</source>
        <translation>关闭串口（或停止等待它）；表单重新出现，可连接其他串口</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>未连接。</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>串口</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>格式</translation>
    </message>
    <message>
        <source>Sensor id</source>
        <translation>传感器编号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Choose a port, or type its path (e.g. /dev/ttyUSB0).</source>
        <translation>请选择串口，或输入其路径（例如 /dev/ttyUSB0）。</translation>
    </message>
    <message>
        <source>Connected to %1; Disconnect (Ctrl+D) to choose another port</source>
        <translation>已连接到 %1；断开（Ctrl+D）后可选择其他串口</translation>
    </message>
    <message>
        <source>MAVLink: which of the flight controller&apos;s compasses to calibrate (1 streams as SCALED_IMU, 2 as SCALED_IMU2, 3 as SCALED_IMU3); once the vehicle is identified each is named with its device id, and choosing another reconnects on it</source>
        <translation>MAVLink：要校准飞控的哪个罗盘（1 以 SCALED_IMU 发送，2 以 SCALED_IMU2 发送，3 以 SCALED_IMU3 发送）；识别出飞行器后，每个罗盘都会标出其设备 ID，选择另一个罗盘会改连到该罗盘</translation>
    </message>
    <message>
        <source>Compass %1</source>
        <translation>罗盘 %1</translation>
    </message>
    <message>
        <source>Compass</source>
        <translation>罗盘</translation>
    </message>
    <message>
        <source>Compass %1 — device id %2</source>
        <translation>罗盘 %1 — 设备 ID %2</translation>
    </message>
    <message>
        <source>Compass %1 — no device id</source>
        <translation>罗盘 %1 — 无设备 ID</translation>
    </message>
</context>
<context>
    <name>magbench::CoveragePanel</name>
    <message>
        <source>coverage %p %</source>
        <translation>覆盖率 %p %</translation>
    </message>
    <message>
        <source>The field directions seen so far, in the sensor&apos;s frame. Across: the heading about z (+x, +y, −x, −y); up and down: from +z (top) to −z (bottom). Each cell is the same share of the sphere.</source>
        <translation>到目前为止在传感器坐标系中出现过的磁场方向。横向：绕 z 轴的方位（+x、+y、−x、−y）；纵向：从 +z（顶部）到 −z（底部）。每个单元占球面的面积相同。</translation>
    </message>
    <message>
        <source>Connect a magnetometer to begin</source>
        <translation>连接磁强计即可开始</translation>
    </message>
    <message>
        <source>one sample</source>
        <translation>1 个样本</translation>
    </message>
    <message>
        <source>1–%1 samples</source>
        <translation>1–%1 个样本</translation>
    </message>
    <message>
        <source>empty</source>
        <translation>空</translation>
    </message>
    <message>
        <source>covered</source>
        <translation>已覆盖</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步（共 %2 步）：%3</translation>
    </message>
    <message>
        <source>Done: every gate passes</source>
        <translation>完成：全部质量门限通过</translation>
    </message>
    <message>
        <source>Save the profile (Ctrl+S), or restart the collection (Ctrl+R) for another sensor.</source>
        <translation>保存校准配置文件（Ctrl+S），或为另一个传感器重新开始采集（Ctrl+R）。</translation>
    </message>
    <message>
        <source>Finished on request</source>
        <translation>已按要求结束</translation>
    </message>
    <message>
        <source>The collection stopped with the gates as they stand. Restart (Ctrl+R) to collect again.</source>
        <translation>采集已停止，质量门限保持当前状态。重新开始（Ctrl+R）可再次采集。</translation>
    </message>
    <message>
        <source>idle: the collection is over, the sensor may rest · %1 of %2 samples kept</source>
        <translation>空闲：采集已结束，传感器可以静置 · 已采纳 %1 / %2 个样本</translation>
    </message>
    <message>
        <source>turning %1°/s · jitter %2 nT · %3 of %4 samples kept%5</source>
        <translation>转速 %1°/s · 抖动 %2 nT · 已采纳 %3 / %4 个样本%5</translation>
    </message>
    <message>
        <source>How fast the field direction turns in the sensor (°/s; under %1°/s while a step says &quot;slowly&quot;, under %2°/s otherwise), how much |B| jumps between samples, and the samples kept: a sample is kept for the fit only when its direction is at least %3° from every one kept so far, so holding still or going over covered directions adds nothing. All samples are plotted and recorded.</source>
        <translation>磁场方向在传感器中转动的速度（°/s；步骤要求“缓慢”时低于 %1°/s，否则低于 %2°/s）、|B| 在相邻样本间的跳动，以及已采纳的样本：只有当样本方向与已采纳的每个样本都相差至少 %3° 时，它才会被采纳用于拟合，因此保持不动或重复经过已覆盖的方向不会增加样本。所有样本都会绘制和记录。</translation>
    </message>
    <message>
        <source>A recording, calibrated</source>
        <translation>记录，已校准</translation>
    </message>
    <message>
        <source>The corrected field directions of its %1 samples. Connect a device to collect live again.</source>
        <translation>其 %1 个样本校正后的磁场方向。连接设备可重新实时采集。</translation>
    </message>
    <message>
        <source>%1 samples, from a file: no motion to measure</source>
        <translation>%1 个样本，来自文件：无运动可测</translation>
    </message>
    <message>
        <source>A recording is on show: all of its samples were fitted</source>
        <translation>正在显示一条记录：其全部样本都参与了拟合</translation>
    </message>
    <message>
        <source>turn here</source>
        <translation>转向这里</translation>
    </message>
    <message>
        <source>The coverage gate&apos;s figure: the share of the 100 equal-area cells of field directions that hold a sample, corrected by the latest fit; the fit needs 70 % by default</source>
        <translation>覆盖率门限的数值：100 个等面积磁场方向单元中含有样本的比例，按最新拟合校正；拟合默认需要 70 %</translation>
    </message>
</context>
<context>
    <name>magbench::ExportDialog</name>
    <message>
        <source>MotionCal / Adafruit calibration packet (.bin)</source>
        <translation>MotionCal / Adafruit 校准数据包 (.bin)</translation>
    </message>
    <message>
        <source>ArduPilot parameters (.param)</source>
        <translation>ArduPilot 参数 (.param)</translation>
    </message>
    <message>
        <source>PX4 parameters (.params)</source>
        <translation>PX4 参数 (.params)</translation>
    </message>
    <message>
        <source>C header for your own firmware (.h)</source>
        <translation>用于自有固件的 C 头文件 (.h)</translation>
    </message>
    <message>
        <source>MagBench profile (.json)</source>
        <translation>MagBench 校准配置文件 (.json)</translation>
    </message>
    <message>
        <source>Which of ArduPilot&apos;s compasses: 1 writes COMPASS_OFS_X …, 2 COMPASS_OFS2_X …, 3 COMPASS_OFS3_X …</source>
        <translation>ArduPilot 的第几个罗盘：1 写入 COMPASS_OFS_X …，2 写入 COMPASS_OFS2_X …，3 写入 COMPASS_OFS3_X …</translation>
    </message>
    <message>
        <source>Which of PX4&apos;s magnetometer calibrations: n writes CAL_MAGn_XOFF …</source>
        <translation>PX4 的第几组磁强计校准：n 写入 CAL_MAGn_XOFF …</translation>
    </message>
    <message>
        <source>Export for firmware</source>
        <translation>导出到固件</translation>
    </message>
    <message>
        <source>Compass</source>
        <translation>罗盘</translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation>磁强计</translation>
    </message>
    <message>
        <source>(1: COMPASS_OFS_…, 2: COMPASS_OFS2_…, 3: COMPASS_OFS3_…)</source>
        <translation>（1 对应 COMPASS_OFS_…，2 对应 COMPASS_OFS2_…，3 对应 COMPASS_OFS3_…）</translation>
    </message>
    <message>
        <source>(n: CAL_MAGn_…; PX4 matches it to the sensor by CAL_MAGn_ID)</source>
        <translation>（n 对应 CAL_MAGn_…；PX4 按 CAL_MAGn_ID 将其与传感器对应）</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Choose the folder and the name of the file</source>
        <translation>选择文件夹和文件名</translation>
    </message>
    <message>
        <source>The file to write; the target&apos;s extension is added when none is typed</source>
        <translation>要写入的文件；未输入扩展名时自动添加目标的扩展名</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Write the file for the target chosen</source>
        <translation>为所选目标写入文件</translation>
    </message>
    <message>
        <source>Which firmware or tool is the calibration for?</source>
        <translation>此校准用于哪种固件或工具？</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>a MotionCal / Adafruit board</source>
        <translation>MotionCal / Adafruit 开发板</translation>
    </message>
    <message>
        <source>ArduPilot compass %1</source>
        <translation>ArduPilot 罗盘 %1</translation>
    </message>
    <message>
        <source>PX4 magnetometer %1 (CAL_MAG%1)</source>
        <translation>PX4 磁强计 %1（CAL_MAG%1）</translation>
    </message>
    <message>
        <source>your own firmware</source>
        <translation>自有固件</translation>
    </message>
    <message>
        <source>MagBench (the whole profile)</source>
        <translation>MagBench（完整校准配置文件）</translation>
    </message>
    <message>
        <source>send it to the board over its serial port, as MotionCal does (Teensy NXPMotionSense, Adafruit sensor calibration); Device → Write to device sends it to the board connected</source>
        <translation>像 MotionCal 那样通过串口发送到开发板（Teensy NXPMotionSense、Adafruit 传感器校准）；“设备 → 写入设备”会将其发送到已连接的开发板</translation>
    </message>
    <message>
        <source>load it in Mission Planner → Config → Full Parameter List (Load from file, then Write Params)</source>
        <translation>在 Mission Planner → Config → Full Parameter List 中加载（Load from file，然后 Write Params）</translation>
    </message>
    <message>
        <source>load it in QGroundControl → Vehicle Setup → Parameters → Tools → Load from file</source>
        <translation>在 QGroundControl → Vehicle Setup → Parameters → Tools → Load from file 中加载</translation>
    </message>
    <message>
        <source>#include it in your firmware: magbench_apply() corrects each raw reading</source>
        <translation>在固件中 #include 它：magbench_apply() 校正每个原始读数</translation>
    </message>
    <message>
        <source>open it in MagBench (File → Open profile to verify) or keep it with the sensor&apos;s records</source>
        <translation>在 MagBench 中打开（文件 → 打开校准配置文件以验证），或与传感器的档案一起保存</translation>
    </message>
    <message>
        <source>Written %1 for %2; %3.</source>
        <translation>已为 %2 写入 %1；%3。</translation>
    </message>
    <message>
        <source>Replace the file?</source>
        <translation>替换文件吗？</translation>
    </message>
    <message>
        <source>%1 exists already. Replace it?</source>
        <translation>%1 已存在。要替换吗？</translation>
    </message>
    <message>
        <source>Export for %1</source>
        <translation>为 %1 导出</translation>
    </message>
    <message>
        <source>%1 (*.%2)</source>
        <translation>%1 (*.%2)</translation>
    </message>
    <message>
        <source>%1.</source>
        <translation>%1。</translation>
    </message>
    <message>
        <source>e.g. 396825</source>
        <translation>例如：396825</translation>
    </message>
    <message>
        <source>The compass&apos;s device id, as the vehicle&apos;s CAL_MAGn_ID (or COMPASS_DEV_ID) or QGroundControl shows it; decimal or 0x hexadecimal. PX4 needs it; ArduPilot&apos;s file gets it as a COMPASS_DEV_ID line.</source>
        <translation>罗盘的设备 ID，即飞行器的 CAL_MAGn_ID（或 COMPASS_DEV_ID）或 QGroundControl 所显示的值；十进制或 0x 十六进制。PX4 必需；ArduPilot 的文件中写为一行 COMPASS_DEV_ID。</translation>
    </message>
    <message>
        <source>Device id</source>
        <translation>设备 ID</translation>
    </message>
    <message>
        <source>(PX4: needed; filled in from a vehicle&apos;s profile)</source>
        <translation>（PX4：必需；从飞行器的校准配置文件自动填入）</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a device id: give a whole number from 0 to 4294967295 (or 0x…), as the vehicle shows it.</source>
        <translation>“%1”不是设备 ID：请按飞行器所显示的值，给出 0 到 4294967295 之间的整数（或 0x…）。</translation>
    </message>
    <message>
        <source>PX4 ties a calibration to its compass by CAL_MAGn_ID: give the compass&apos;s device id, as the vehicle&apos;s CAL_MAGn_ID or QGroundControl shows it.</source>
        <translation>PX4 通过 CAL_MAGn_ID 把校准绑定到对应的罗盘：请给出该罗盘的设备 ID，即飞行器的 CAL_MAGn_ID 或 QGroundControl 所显示的值。</translation>
    </message>
</context>
<context>
    <name>magbench::GatesPanel</name>
    <message>
        <source>When it fails: %1</source>
        <translation>未通过时：%1</translation>
    </message>
    <message>
        <source>gate</source>
        <translation>质量门限</translation>
    </message>
    <message>
        <source>Each quality gate of the fit: pass or FAIL, its value and what it needs. Point at a row for what it checks and what to do.</source>
        <translation>拟合的每项质量门限：通过或未通过、其数值及要求。将鼠标指向某一行，可查看它检查什么以及如何处理。</translation>
    </message>
    <message>
        <source>No fit yet: the gates appear once enough directions are covered.</source>
        <translation>尚无拟合：覆盖足够多的方向后将显示质量门限。</translation>
    </message>
    <message>
        <source>● pass</source>
        <translation>● 通过</translation>
    </message>
    <message>
        <source>● FAIL</source>
        <translation>● 未通过</translation>
    </message>
</context>
<context>
    <name>magbench::HelpDialog</name>
    <message>
        <source>MagBench help</source>
        <translation>MagBench 帮助</translation>
    </message>
    <message>
        <source>Quick guide</source>
        <translation>快速指南</translation>
    </message>
    <message>
        <source>Quality gates</source>
        <translation>质量门限</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>About</source>
        <translation>关于</translation>
    </message>
    <message>
        <source>Close the help</source>
        <translation>关闭帮助</translation>
    </message>
    <message>
        <source>Connect the magnetometer (or start the simulated one), type the sensor&apos;s serial number, and turn the sensor as each step says. Samples are kept only when their field direction is new; the map fills as you turn, and the fit runs by itself. Keep away from iron, magnets and running electronics.</source>
        <translation>连接磁强计（或启动模拟磁强计），输入传感器的序列号，然后按每一步的说明转动传感器。只有磁场方向是新的样本才会被采纳；随着转动，覆盖图逐渐填满，拟合会自动进行。请远离铁器、磁铁和正在运行的电子设备。</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步（共 %2 步）：%3</translation>
    </message>
    <message>
        <source>The step ends at %1 % coverage.</source>
        <translation>覆盖率达到 %1 % 时此步骤结束。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Done&lt;/b&gt;&lt;br&gt;When every quality gate passes the bench says PASS (and beeps, if the bench settings say so). Save the profile (Ctrl+S), write it into the device (Ctrl+U) or export it for the firmware (Ctrl+E); Restart (Ctrl+R) for the next sensor.</source>
        <translation>&lt;b&gt;完成&lt;/b&gt;&lt;br&gt;全部质量门限通过时，校准台显示“通过”（若校准台设置如此，还会发出提示音）。保存校准配置文件（Ctrl+S）、写入设备（Ctrl+U）或导出到固件（Ctrl+E）；重新开始（Ctrl+R）以校准下一个传感器。</translation>
    </message>
    <message>
        <source>A calibration passes when every gate does. Each row of the gate table says the value, what it needs, and what to do when it fails; point at a row for more.</source>
        <translation>每项质量门限都通过时，校准才算通过。质量门限表的每一行给出数值、要求以及未通过时如何处理；将鼠标指向某一行可查看更多。</translation>
    </message>
    <message>
        <source>When it fails: %1</source>
        <translation>未通过时：%1</translation>
    </message>
    <message>
        <source>keys</source>
        <translation>按键</translation>
    </message>
    <message>
        <source>what it does</source>
        <translation>功能</translation>
    </message>
    <message>
        <source>The window&apos;s keyboard shortcuts, as its menus have them</source>
        <translation>窗口的键盘快捷键，与菜单中的一致</translation>
    </message>
    <message>
        <source>&lt;h3&gt;MagBench %1&lt;/h3&gt;&lt;p&gt;The magnetometer calibration workstation: guided collection, the paper&apos;s nine-parameter scalar fit with uncertainties, quality gates, certificates and firmware exports.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Built with&lt;/b&gt;&lt;/p&gt;&lt;ul&gt;&lt;li&gt;Qt %2 — GNU LGPL version 3 (The Qt Company and contributors)&lt;/li&gt;&lt;li&gt;Ceres Solver %3 — BSD 3-clause licence (Google)&lt;/li&gt;&lt;li&gt;Eigen %4 — Mozilla Public License 2.0 (MPL2)&lt;/li&gt;&lt;li&gt;GeographicLib — MIT licence (Charles Karney)&lt;/li&gt;&lt;li&gt;World Magnetic Model (WMM2025) — public domain, by NOAA NCEI and the British Geological Survey (BGS)&lt;/li&gt;&lt;/ul&gt;</source>
        <translation>&lt;h3&gt;MagBench %1&lt;/h3&gt;&lt;p&gt;磁强计校准工作站：引导采集、论文的九参数标量拟合（含不确定度）、质量门限、校准证书和固件导出。&lt;/p&gt;&lt;p&gt;&lt;b&gt;使用的组件&lt;/b&gt;&lt;/p&gt;&lt;ul&gt;&lt;li&gt;Qt %2 — GNU LGPL 第 3 版（The Qt Company 及贡献者）&lt;/li&gt;&lt;li&gt;Ceres Solver %3 — BSD 三条款许可证（Google）&lt;/li&gt;&lt;li&gt;Eigen %4 — Mozilla Public License 2.0 (MPL2)&lt;/li&gt;&lt;li&gt;GeographicLib — MIT 许可证（Charles Karney）&lt;/li&gt;&lt;li&gt;世界地磁模型（WMM2025）— 公有领域，由 NOAA NCEI 与英国地质调查局（BGS）发布&lt;/li&gt;&lt;/ul&gt;</translation>
    </message>
    <message>
        <source>It ends when every gate passes: the coverage gate needs %1 %, and more coverage makes a better calibration.</source>
        <translation>全部质量门限通过时结束：覆盖率门限需要 %1 %，覆盖越多，校准越好。</translation>
    </message>
</context>
<context>
    <name>magbench::HistoryPanel</name>
    <message>
        <source>id</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>date (UTC)</source>
        <translation>日期 (UTC)</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>rms (nT)</source>
        <translation>均方根 (nT)</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>older</source>
        <translation>较早</translation>
    </message>
    <message>
        <source>newer</source>
        <translation>较新</translation>
    </message>
    <message>
        <source>change</source>
        <translation>变化</translation>
    </message>
    <message>
        <source>in σ</source>
        <translation>以 σ 计</translation>
    </message>
    <message>
        <source>Drift</source>
        <translation>漂移</translation>
    </message>
    <message>
        <source>days since the first calibration</source>
        <translation>距首次校准的天数</translation>
    </message>
    <message>
        <source>+1σ</source>
        <translation>+1σ</translation>
    </message>
    <message>
        <source>−1σ</source>
        <translation>−1σ</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>重新加载</translation>
    </message>
    <message>
        <source>Compare the two selected</source>
        <translation>比较所选的两项</translation>
    </message>
    <message>
        <source>Open to verify</source>
        <translation>打开以验证</translation>
    </message>
    <message>
        <source>The sensor whose calibrations are listed (by its serial number)</source>
        <translation>列出其校准的传感器（按序列号）</translation>
    </message>
    <message>
        <source>The parameter whose value over time the drift chart draws, with ±1σ</source>
        <translation>漂移图绘制其随时间变化的参数，附 ±1σ</translation>
    </message>
    <message>
        <source>Read the history again (another bench may have saved into it)</source>
        <translation>重新读取校准历史（其他校准台可能已保存到其中）</translation>
    </message>
    <message>
        <source>Select two calibrations (Ctrl+click) and compare their parameters; a change beyond 3σ is marked</source>
        <translation>选择两次校准（Ctrl+单击）并比较其参数；超过 3σ 的变化会被标出</translation>
    </message>
    <message>
        <source>Apply the selected calibration to what is on show, to verify the sensor</source>
        <translation>将所选校准应用到当前显示的数据上，以验证传感器</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Drift of</source>
        <translation>漂移参数</translation>
    </message>
    <message>
        <source>Select two calibrations to compare (Ctrl+click).</source>
        <translation>选择两次校准进行比较（Ctrl+单击）。</translation>
    </message>
    <message>
        <source>History: %1</source>
        <translation>校准历史：%1</translation>
    </message>
    <message>
        <source>No calibration saved yet: every saved profile lands here.</source>
        <translation>尚未保存任何校准：每个保存的校准配置文件都会出现在这里。</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>Calibration %1 against %2: a change beyond 3σ is marked.</source>
        <translation>校准 %1 与 %2 对比：超过 3σ 的变化已标出。</translation>
    </message>
    <message>
        <source>minutes since the first calibration</source>
        <translation>距首次校准的分钟数</translation>
    </message>
    <message>
        <source>hours since the first calibration</source>
        <translation>距首次校准的小时数</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>校准</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>History: %1. Warning: %2.</source>
        <translation>校准历史：%1。警告：%2。</translation>
    </message>
</context>
<context>
    <name>magbench::HistorySettingsBox</name>
    <message>
        <source>History (every calibration filed)</source>
        <translation>校准历史（存档每次校准）</translation>
    </message>
    <message>
        <source>This computer</source>
        <translation>本机</translation>
    </message>
    <message>
        <source>A shared PostgreSQL server</source>
        <translation>共享的 PostgreSQL 服务器</translation>
    </message>
    <message>
        <source>The shared database every bench files into; while it cannot be reached, calibrations wait in a queue on this computer and are sent when it is back</source>
        <translation>各校准台共同存档的共享数据库；无法连接时，校准在本机队列中等待，恢复连接后再发送</translation>
    </message>
    <message>
        <source>The SQLite file in this computer&apos;s data folder: %1</source>
        <translation>本机数据文件夹中的 SQLite 文件：%1</translation>
    </message>
    <message>
        <source>e.g. Bench 2</source>
        <translation>例如：2 号校准台</translation>
    </message>
    <message>
        <source>This bench&apos;s name, filed with each calibration and shown in the lot statistics</source>
        <translation>本校准台的名称，随每次校准存档，并显示在批次统计中</translation>
    </message>
    <message>
        <source>Try</source>
        <translation>测试</translation>
    </message>
    <message>
        <source>Open the history as set here and say what was found</source>
        <translation>按此处的设置打开校准历史，并显示结果</translation>
    </message>
    <message>
        <source>Server URL</source>
        <translation>服务器 URL</translation>
    </message>
    <message>
        <source>Bench name</source>
        <translation>校准台名称</translation>
    </message>
    <message>
        <source>The shared history is given as postgresql://user@server:port/database.</source>
        <translation>共享校准历史须写作 postgresql://user@server:port/database。</translation>
    </message>
    <message>
        <source>The bench name must be plain text of at most 200 characters.</source>
        <translation>校准台名称必须是不超过 200 个字符的纯文本。</translation>
    </message>
    <message>
        <source>Cannot be reached now: %1. Calibrations would wait in this computer&apos;s queue.</source>
        <translation>当前无法连接：%1。校准将在本机队列中等待。</translation>
    </message>
    <message>
        <source>Cannot be opened: %1</source>
        <translation>无法打开：%1</translation>
    </message>
    <message>
        <source>%1: %2 sensors in it.</source>
        <translation>%1：其中有 %2 个传感器。</translation>
    </message>
    <message>
        <source>One PostgreSQL database for every bench: each calibration is filed there, with this bench&apos;s name</source>
        <translation>所有校准台共用一个 PostgreSQL 数据库：每次校准都存入其中，并记下本校准台的名称</translation>
    </message>
</context>
<context>
    <name>magbench::LinePanel</name>
    <message>
        <source>&amp;Retry</source>
        <translation>重试(&amp;R)</translation>
    </message>
    <message>
        <source>Re&amp;ject</source>
        <translation>剔除(&amp;J)</translation>
    </message>
    <message>
        <source>&amp;Finish now</source>
        <translation>立即结束(&amp;F)</translation>
    </message>
    <message>
        <source>Scan or type the sensor id, then Enter</source>
        <translation>扫描或输入传感器编号，然后按 Enter</translation>
    </message>
    <message>
        <source>A barcode scanner types the id and Enter; so can you. Enter starts the guided collection on the connected device.</source>
        <translation>条码扫描枪会输入编号并按 Enter；您也可以手动输入。按 Enter 即在已连接的设备上开始引导采集。</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>可选</translation>
    </message>
    <message>
        <source>The production lot the next sensors belong to: kept in their profiles and the history, for the lot&apos;s statistics</source>
        <translation>接下来的传感器所属的生产批次：记录在其校准配置文件和校准历史中，用于批次统计</translation>
    </message>
    <message>
        <source>Sensor &amp;id</source>
        <translation>传感器编号(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Lot</source>
        <translation>批次(&amp;L)</translation>
    </message>
    <message>
        <source>The same sensor again: a new collection from nothing</source>
        <translation>对同一传感器重来：从零开始新的采集</translation>
    </message>
    <message>
        <source>Put the sensor aside: recorded in the history as rejected, and counted</source>
        <translation>将该传感器剔除：在校准历史中记为已剔除，并计入统计</translation>
    </message>
    <message>
        <source>Fit what is collected and stop, the gates as they stand (Ctrl+Return)</source>
        <translation>拟合已采集的样本并停止，质量门限保持当前状态（Ctrl+Return）</translation>
    </message>
    <message>
        <source>sensors</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>剔除</translation>
    </message>
    <message>
        <source>median minutes per sensor</source>
        <translation>每个传感器用时中位数（分钟）</translation>
    </message>
    <message>
        <source>Scan the next sensor</source>
        <translation>请扫描下一个传感器</translation>
    </message>
    <message>
        <source>Collecting — turn it</source>
        <translation>采集中——请转动传感器</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>%1 sensors · %2 passed · %3 rejected · median %4 min per sensor</source>
        <translation>%1 个传感器 · %2 个通过 · %3 个剔除 · 每个传感器用时中位数 %4 分钟</translation>
    </message>
</context>
<context>
    <name>magbench::LivePlot</name>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
</context>
<context>
    <name>magbench::MainWindow</name>
    <message>
        <source>Total field |B|</source>
        <translation>总场 |B|</translation>
    </message>
    <message>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <source>Shake error per 1° of turn (the change of |B| the sensor&apos;s own errors cause)</source>
        <translation>每转动 1° 的晃动误差（传感器自身误差引起的 |B| 变化）</translation>
    </message>
    <message>
        <source>Raw x, y, z</source>
        <translation>原始 x、y、z</translation>
    </message>
    <message>
        <source>Residuals of the fit (|B| − reference)</source>
        <translation>拟合残差（|B| − 参考值）</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>residual (nT)</source>
        <translation>残差 (nT)</translation>
    </message>
    <message>
        <source>Corrected − reference</source>
        <translation>校正后 − 参考值</translation>
    </message>
    <message>
        <source>MagBench — magnetometer calibration</source>
        <translation>MagBench — 磁强计校准</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>原始</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>参考值</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>samples per bin</source>
        <translation>每区间样本数</translation>
    </message>
    <message>
        <source>|B|</source>
        <translation>|B|</translation>
    </message>
    <message>
        <source>field</source>
        <translation>磁场</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Field and shake</source>
        <translation>磁场与晃动</translation>
    </message>
    <message>
        <source>Raw axes</source>
        <translation>原始三轴</translation>
    </message>
    <message>
        <source>3-D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>Fit result</source>
        <translation>拟合结果</translation>
    </message>
    <message>
        <source>History</source>
        <translation>校准历史</translation>
    </message>
    <message>
        <source>No calibration history: %1</source>
        <translation>无校准历史：%1</translation>
    </message>
    <message>
        <source>the stored calibration of %1</source>
        <translation>%1 的已存校准</translation>
    </message>
    <message>
        <source>The paper</source>
        <translation>论文</translation>
    </message>
    <message>
        <source>Last 30 s</source>
        <translation>最近 30 s</translation>
    </message>
    <message>
        <source>Last 5 min</source>
        <translation>最近 5 min</translation>
    </message>
    <message>
        <source>Last hour</source>
        <translation>最近 1 小时</translation>
    </message>
    <message>
        <source>Everything</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>How much of the live stream the plots show</source>
        <translation>曲线显示多长时间的实时数据</translation>
    </message>
    <message>
        <source>fitting</source>
        <translation>正在拟合</translation>
    </message>
    <message>
        <source>Calibration not confirmed</source>
        <translation>校准未确认</translation>
    </message>
    <message>
        <source>Pick a port from the list (Refresh updates it), or type its path.</source>
        <translation>请从列表中选择串口（“刷新”可更新列表），或输入其路径。</translation>
    </message>
    <message>
        <source>Recording stopped: %1. The samples are still collected here.</source>
        <translation>记录已停止：%1。样本仍在此处采集。</translation>
    </message>
    <message>
        <source>Connect a magnetometer, or try the simulated one (Ctrl+M).</source>
        <translation>请连接磁强计，或试用模拟磁强计（Ctrl+M）。</translation>
    </message>
    <message>
        <source>&amp;Save profile…</source>
        <translation>保存校准文件(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Certificate…</source>
        <translation>校准证书(&amp;C)…</translation>
    </message>
    <message>
        <source>&amp;Export for firmware…</source>
        <translation>导出到固件(&amp;E)…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>&amp;Write to device…</source>
        <translation>写入设备(&amp;W)…</translation>
    </message>
    <message>
        <source>Ctrl+U</source>
        <translation>Ctrl+U</translation>
    </message>
    <message>
        <source>&amp;Finish now</source>
        <translation>立即结束(&amp;F)</translation>
    </message>
    <message>
        <source>Ctrl+Return</source>
        <translation>Ctrl+Return</translation>
    </message>
    <message>
        <source>&amp;Restart</source>
        <translation>重新开始(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>&amp;Bench settings…</source>
        <translation>校准台设置(&amp;B)…</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>操作</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open profile to verify…</source>
        <translation>打开校准配置文件以验证(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Calibrate a recording…</source>
        <translation>校准一条记录(&amp;C)…</translation>
    </message>
    <message>
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Device</source>
        <translation>设备(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>连接(&amp;C)</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Open the port chosen in the connection panel (Ctrl+K).</source>
        <translation>打开连接面板中选择的串口（Ctrl+K）。</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>断开(&amp;D)</translation>
    </message>
    <message>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <source>Close the port, or stop waiting for it (Ctrl+D).</source>
        <translation>关闭串口，或停止等待它（Ctrl+D）。</translation>
    </message>
    <message>
        <source>&amp;Simulated magnetometer</source>
        <translation>模拟磁强计(&amp;S)</translation>
    </message>
    <message>
        <source>Ctrl+M</source>
        <translation>Ctrl+M</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Quick guide</source>
        <translation>快速指南(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;About MagBench</source>
        <translation>关于 MagBench(&amp;A)</translation>
    </message>
    <message>
        <source>The calibration certificate of what is on show, as PDF (Ctrl+P).</source>
        <translation>当前显示内容的校准证书，PDF 格式（Ctrl+P）。</translation>
    </message>
    <message>
        <source>Write the calibration for a firmware: MotionCal, ArduPilot, PX4, a C header or JSON (Ctrl+E).</source>
        <translation>为固件写出校准：MotionCal、ArduPilot、PX4、C 头文件或 JSON（Ctrl+E）。</translation>
    </message>
    <message>
        <source>Start the collection afresh, for another sensor or another try (Ctrl+R).</source>
        <translation>重新开始采集，用于另一个传感器或再试一次（Ctrl+R）。</translation>
    </message>
    <message>
        <source>The bench: reference field, units, gates, history, sound.</source>
        <translation>校准台：参考磁场、单位、质量门限、校准历史、提示音。</translation>
    </message>
    <message>
        <source>fitted |B| (no reference)</source>
        <translation>拟合的 |B|（无参考磁场）</translation>
    </message>
    <message>
        <source>Corrected − fitted |B|</source>
        <translation>校正后 − 拟合的 |B|</translation>
    </message>
    <message>
        <source>The fit failed: %1</source>
        <translation>拟合失败：%1</translation>
    </message>
    <message>
        <source>Live collection</source>
        <translation>实时采集</translation>
    </message>
    <message>
        <source>PASS — %1, residual %2 nT over %3 samples</source>
        <translation>通过 — %1，残差 %2 nT，共 %3 个样本</translation>
    </message>
    <message>
        <source>FAIL — %1 (%2 samples)</source>
        <translation>未通过 — %1（%2 个样本）</translation>
    </message>
    <message>
        <source>Not yet: %1 (fit of %2 samples)</source>
        <translation>尚未通过：%1（%2 个样本的拟合）</translation>
    </message>
    <message>
        <source>The calibration has no sensor id: type the sensor&apos;s serial number first (the history keeps calibrations by sensor, and two sensors under one name would look like drift).</source>
        <translation>此校准没有传感器编号：请先输入传感器的序列号（校准历史按传感器保存校准，两个传感器用同一个名称会看起来像漂移）。</translation>
    </message>
    <message>
        <source>Sensor id</source>
        <translation>传感器编号</translation>
    </message>
    <message>
        <source>Which sensor is this? Type its serial number for %1 (the history keeps calibrations by sensor).</source>
        <translation>这是哪个传感器？请输入其序列号，用于%1（校准历史按传感器保存校准）。</translation>
    </message>
    <message>
        <source>Not done: no sensor id.</source>
        <translation>未完成：没有传感器编号。</translation>
    </message>
    <message>
        <source>the certificate</source>
        <translation>校准证书</translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation>校准证书</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>No certificate</source>
        <translation>未生成校准证书</translation>
    </message>
    <message>
        <source>Certificate written to %1</source>
        <translation>校准证书已写入 %1</translation>
    </message>
    <message>
        <source>%1, the simulated magnetometer</source>
        <translation>%1，模拟磁强计</translation>
    </message>
    <message>
        <source>There is no calibration on show to write.</source>
        <translation>当前没有可写入的校准。</translation>
    </message>
    <message>
        <source>No device is connected: connect the magnetometer the calibration is for.</source>
        <translation>未连接设备：请连接此校准所属的磁强计。</translation>
    </message>
    <message>
        <source>This device speaks %1, which cannot take a calibration over serial; use File → Export for firmware instead.</source>
        <translation>此设备使用 %1，无法通过串口接收校准；请改用“文件 → 导出到固件”。</translation>
    </message>
    <message>
        <source>The device&apos;s format is not known yet.</source>
        <translation>设备的数据格式尚未识别。</translation>
    </message>
    <message>
        <source>A write is already under way.</source>
        <translation>写入正在进行中。</translation>
    </message>
    <message>
        <source>no sensor id</source>
        <translation>无传感器编号</translation>
    </message>
    <message>
        <source>this connection&apos;s live session (sensor %1), model %2</source>
        <translation>此连接的实时会话（传感器 %1），模型 %2</translation>
    </message>
    <message>
        <source>the recording %1 (sensor %2), model %3</source>
        <translation>记录 %1（传感器 %2），模型 %3</translation>
    </message>
    <message>
        <source>It is the calibration of a recording (%1), not of the sensor connected now: a recording is often of another sensor.</source>
        <translation>这是一条记录（%1）的校准，而不是当前所连接传感器的校准：记录往往来自另一个传感器。</translation>
    </message>
    <message>
        <source>the profile %1 (sensor %2, %3), model %4</source>
        <translation>校准配置文件 %1（传感器 %2，%3），模型 %4</translation>
    </message>
    <message>
        <source>It is the stored calibration of sensor %1, but the connected sensor is %2.</source>
        <translation>这是传感器 %1 的已存校准，但所连接的传感器是 %2。</translation>
    </message>
    <message>
        <source>not named</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>Its verdict is FAIL: %1.</source>
        <translation>其结论为未通过：%1。</translation>
    </message>
    <message>
        <source>Not written: %1</source>
        <translation>未写入：%1</translation>
    </message>
    <message>
        <source>Not written</source>
        <translation>未写入</translation>
    </message>
    <message>
        <source>Write to device</source>
        <translation>写入设备</translation>
    </message>
    <message>
        <source>Write</source>
        <translation>写入</translation>
    </message>
    <message>
        <source>Write anyway</source>
        <translation>仍然写入</translation>
    </message>
    <message>
        <source>Not written.</source>
        <translation>未写入。</translation>
    </message>
    <message>
        <source>Not exported</source>
        <translation>未导出</translation>
    </message>
    <message>
        <source>the firmware file</source>
        <translation>固件文件</translation>
    </message>
    <message>
        <source>Export a FAIL calibration?</source>
        <translation>导出未通过的校准吗？</translation>
    </message>
    <message>
        <source>This calibration did not pass: %1.

A firmware file of it puts a failed calibration into a device.</source>
        <translation>此校准未通过：%1。

用它生成的固件文件会把未通过的校准放进设备。</translation>
    </message>
    <message>
        <source>Export anyway</source>
        <translation>仍然导出</translation>
    </message>
    <message>
        <source>Exported</source>
        <translation>已导出</translation>
    </message>
    <message>
        <source>In %1.</source>
        <translation>位于 %1。</translation>
    </message>
    <message>
        <source>Not saved</source>
        <translation>未保存</translation>
    </message>
    <message>
        <source>The profile on show is saved already.</source>
        <translation>当前显示的校准配置文件已保存。</translation>
    </message>
    <message>
        <source>the profile</source>
        <translation>校准配置文件</translation>
    </message>
    <message>
        <source>Save a FAIL calibration?</source>
        <translation>保存未通过的校准吗？</translation>
    </message>
    <message>
        <source>This calibration did not pass: %1.

Saved, it goes into the history marked FAIL.</source>
        <translation>此校准未通过：%1。

保存后，它将以“未通过”标记存入校准历史。</translation>
    </message>
    <message>
        <source>Save anyway</source>
        <translation>仍然保存</translation>
    </message>
    <message>
        <source>Save calibration profile</source>
        <translation>保存校准配置文件</translation>
    </message>
    <message>
        <source>Profiles (*.json)</source>
        <translation>校准配置文件 (*.json)</translation>
    </message>
    <message>
        <source>%1 is saved; type the next sensor&apos;s id (the sensor id is cleared).</source>
        <translation>%1 已保存；请输入下一个传感器的编号（传感器编号已清空）。</translation>
    </message>
    <message>
        <source>The recording is put away: back to the live view.</source>
        <translation>记录已收起：回到实时视图。</translation>
    </message>
    <message>
        <source>Restarted: a new collection from nothing.</source>
        <translation>已重新开始：从零开始新的采集。</translation>
    </message>
    <message>
        <source>A recording is on show: connect a device to collect.</source>
        <translation>正在显示一条记录：连接设备即可采集。</translation>
    </message>
    <message>
        <source>Too little to fit yet: keep turning until at least 20 samples are kept.</source>
        <translation>样本尚不足以拟合：请继续转动，直到至少采纳 20 个样本。</translation>
    </message>
    <message>
        <source>Finished: every gate passes. Save the profile (Ctrl+S).</source>
        <translation>已结束：全部质量门限通过。请保存校准配置文件（Ctrl+S）。</translation>
    </message>
    <message>
        <source>Finished on request: the gates as they stand. Save the profile (Ctrl+S) or restart (Ctrl+R).</source>
        <translation>已按要求结束：质量门限保持当前状态。请保存校准配置文件（Ctrl+S）或重新开始（Ctrl+R）。</translation>
    </message>
    <message>
        <source>Calibrate a recording</source>
        <translation>校准一条记录</translation>
    </message>
    <message>
        <source>Recordings (*.csv *.txt);;All files (*)</source>
        <translation>记录 (*.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Calibrating a recording</source>
        <translation>正在校准记录</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Not calibrated</source>
        <translation>未校准</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>Recording calibrated: %1 samples, %2. Save the profile (Ctrl+S); Restart or connect a device to go back to the live view.</source>
        <translation>记录已校准：%1 个样本，%2。请保存校准配置文件（Ctrl+S）；重新开始或连接设备可回到实时视图。</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>Open calibration profile</source>
        <translation>打开校准配置文件</translation>
    </message>
    <message>
        <source>Not a usable profile</source>
        <translation>不是可用的校准配置文件</translation>
    </message>
    <message>
        <source>Verifying with %1 (sensor %2): the corrected traces show the profile&apos;s correction until the banner is closed.</source>
        <translation>正在用 %1（传感器 %2）验证：在关闭横幅之前，校正后曲线显示该校准配置文件的校正。</translation>
    </message>
    <message>
        <source>Verification closed: the corrected traces show the %1 again.</source>
        <translation>验证已关闭：校正后曲线重新显示%1。</translation>
    </message>
    <message>
        <source>recording&apos;s fit</source>
        <translation>记录的拟合</translation>
    </message>
    <message>
        <source>live fit</source>
        <translation>实时拟合</translation>
    </message>
    <message>
        <source>corrected (profile of %1)</source>
        <translation>校正后（%1 的校准配置文件）</translation>
    </message>
    <message>
        <source>corrected (the recording&apos;s fit)</source>
        <translation>校正后（记录的拟合）</translation>
    </message>
    <message>
        <source>corrected (live fit)</source>
        <translation>校正后（实时拟合）</translation>
    </message>
    <message>
        <source>Verifying</source>
        <translation>正在验证</translation>
    </message>
    <message>
        <source>%1 (sensor %2): applying it to the recording…</source>
        <translation>%1（传感器 %2）：正在应用到记录…</translation>
    </message>
    <message>
        <source>the reference</source>
        <translation>参考磁场</translation>
    </message>
    <message>
        <source>the profile&apos;s own reference</source>
        <translation>校准配置文件自带的参考磁场</translation>
    </message>
    <message>
        <source>%1 (sensor %2)</source>
        <translation>%1（传感器 %2）</translation>
    </message>
    <message>
        <source>%1: waiting for samples to apply it to.</source>
        <translation>%1：正在等待可应用的样本。</translation>
    </message>
    <message>
        <source>%1: applying it to the samples so far…</source>
        <translation>%1：正在应用到目前的样本…</translation>
    </message>
    <message>
        <source>%1: rms %2 nT against %3 nT (%4) — %5 (needs ≤ %6 nT)</source>
        <translation>%1：相对 %3 nT（%4）的 RMS 为 %2 nT — %5（要求 ≤ %6 nT）</translation>
    </message>
    <message>
        <source>A recording, calibrated — %1</source>
        <translation>记录，已校准 — %1</translation>
    </message>
    <message>
        <source>Nothing was fitted.</source>
        <translation>未进行拟合。</translation>
    </message>
    <message>
        <source>Restart (Ctrl+R) to collect again.</source>
        <translation>重新开始（Ctrl+R）可再次采集。</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>The %1 samples kept so far are on show; connect to start a new collection.</source>
        <translation>正在显示目前已采纳的 %1 个样本；连接后开始新的采集。</translation>
    </message>
    <message>
        <source>Waiting for samples</source>
        <translation>正在等待样本</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <translation>第 %1 步（共 %2 步）</translation>
    </message>
    <message>
        <source>%1 · coverage %2 %</source>
        <translation>%1 · 覆盖率 %2 %</translation>
    </message>
    <message>
        <source>Simulated magnetometer on %1 · %2</source>
        <translation>模拟磁强计，位于 %1 · %2</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>正在启动</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>Nothing to save yet: collect until the gates appear.</source>
        <translation>尚无可保存的内容：请继续采集，直到出现质量门限。</translation>
    </message>
    <message>
        <source>The profile on show is saved already; close the verification to save the live fit.</source>
        <translation>当前显示的校准配置文件已保存；关闭验证后可保存实时拟合。</translation>
    </message>
    <message>
        <source>Save the calibration on show as a profile (Ctrl+S).</source>
        <translation>将当前显示的校准保存为校准配置文件（Ctrl+S）。</translation>
    </message>
    <message>
        <source>Write the calibration on show into the device on %1; asks first (Ctrl+U).</source>
        <translation>将当前显示的校准写入 %1 上的设备；写入前会先询问（Ctrl+U）。</translation>
    </message>
    <message>
        <source>Fit what is collected and stop, the gates as they stand (Ctrl+Return).</source>
        <translation>拟合已采集的样本并停止，质量门限保持当前状态（Ctrl+Return）。</translation>
    </message>
    <message>
        <source>Nothing is being collected.</source>
        <translation>当前没有在采集。</translation>
    </message>
    <message>
        <source>Every gate passes: save the profile (Ctrl+S).</source>
        <translation>全部质量门限通过：请保存校准配置文件（Ctrl+S）。</translation>
    </message>
    <message>
        <source>Bench settings not taken</source>
        <translation>校准台设置未被采用</translation>
    </message>
    <message>
        <source>Bench settings saved: %1. They apply from the next session (Restart, connect or open a recording).</source>
        <translation>校准台设置已保存：%1。从下一次会话起生效（重新开始、连接或打开记录）。</translation>
    </message>
    <message>
        <source>This recording was fitted to %1 nT (%2).</source>
        <translation>此记录按 %1 nT（%2）拟合。</translation>
    </message>
    <message>
        <source>This recording was fitted without a reference (absolute scale unknown).</source>
        <translation>此记录在无参考磁场的情况下拟合（绝对标度未知）。</translation>
    </message>
    <message>
        <source>Reference: %1 nT, the simulator&apos;s (this session only)</source>
        <translation>参考磁场：%1 nT，模拟器自带（仅限本次会话）</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>The bench&apos;s own settings, for the other sources: %1</source>
        <translation>校准台自身的设置，用于其他数据源：%1</translation>
    </message>
    <message>
        <source>(this session was started with another reference: Restart to use it)</source>
        <translation>（本次会话以另一个参考磁场启动：重新开始后才会使用它）</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Units</source>
        <translation>单位(&amp;U)</translation>
    </message>
    <message>
        <source>The unit fields are shown in; files and profiles stay in nT</source>
        <translation>磁场的显示单位；文件和校准配置文件仍使用 nT</translation>
    </message>
    <message>
        <source>Show fields in %1 (1 %1 = %2 nT)</source>
        <translation>以 %1 显示磁场（1 %1 = %2 nT）</translation>
    </message>
    <message>
        <source>Connect a magnetometer or start the simulated one (Device → Simulated magnetometer, Ctrl+M).</source>
        <translation>请连接磁强计，或启动模拟磁强计（设备 → 模拟磁强计，Ctrl+M）。</translation>
    </message>
    <message>
        <source>Connected: waiting for the first samples…</source>
        <translation>已连接：正在等待最初的样本…</translation>
    </message>
    <message>
        <source>The corrected field less the reference shows here after the first fit.</source>
        <translation>首次拟合后，此处显示校正后磁场减去参考值的结果。</translation>
    </message>
    <message>
        <source>The residuals of the fit show here after the first fit.</source>
        <translation>首次拟合后，此处显示拟合残差。</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>样本</translation>
    </message>
    <message>
        <source>raw: up to %1</source>
        <translation>原始：最大 %1</translation>
    </message>
    <message>
        <source>raw (no pairs of samples a 1° turn apart yet)</source>
        <translation>原始（尚无相隔 1° 转动的样本对）</translation>
    </message>
    <message>
        <source>: up to %1</source>
        <translation>：最大 %1</translation>
    </message>
    <message>
        <source>, %1× smaller</source>
        <translation>，缩小为 1/%1</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>The language of the window and the certificate, from the next start</source>
        <translation>窗口和校准证书所用的语言，下次启动时生效</translation>
    </message>
    <message>
        <source>Use %1 from the next start of MagBench</source>
        <translation>下次启动 MagBench 时使用 %1</translation>
    </message>
    <message>
        <source>%1 will be used from the next start of MagBench.</source>
        <translation>下次启动 MagBench 时将使用 %1。</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
    <message>
        <source>; </source>
        <translation>；</translation>
    </message>
    <message>
        <source>Sessions…</source>
        <translation>会话…</translation>
    </message>
    <message>
        <source>The recording is named without a checksum: %1</source>
        <translation>记录文件已注明，但没有校验和：%1</translation>
    </message>
    <message>
        <source>The certificate has no plots: %1</source>
        <translation>证书没有图表：%1</translation>
    </message>
    <message>
        <source>Starting the simulated magnetometer</source>
        <translation>启动模拟磁力计</translation>
    </message>
    <message>
        <source>Pick a port from the list (Refresh updates it), or type its path. Nothing of the session on show changed.</source>
        <translation>请从列表中选择端口（“刷新”可更新列表），或输入其路径。当前显示的会话没有任何改变。</translation>
    </message>
    <message>
        <source>Connecting to %1</source>
        <translation>连接到 %1</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>重新开始</translation>
    </message>
    <message>
        <source>Opening a recording</source>
        <translation>打开记录文件</translation>
    </message>
    <message>
        <source>Save the profile next (Ctrl+S).</source>
        <translation>下一步请保存校准配置文件（Ctrl+S）。</translation>
    </message>
    <message>
        <source>Saved as %1 (sensor %2).</source>
        <translation>已保存为 %1（传感器 %2）。</translation>
    </message>
    <message>
        <source>Already held: the device echoed this calibration, nothing was sent.</source>
        <translation>已经保存：设备回显了此校准，未发送任何内容。</translation>
    </message>
    <message>
        <source>Written into the device and confirmed by its echo%1.</source>
        <translation>已写入设备并由其回显确认%1。</translation>
    </message>
    <message>
        <source>: it holds %1</source>
        <translation>：它现在保存 %1</translation>
    </message>
    <message>
        <source>%1, residual %2 nT over %3 samples. %4</source>
        <translation>%1，%3 个样本的残差 %2 nT。%4</translation>
    </message>
    <message>
        <source>Device lost — waiting for it</source>
        <translation>设备已断开——正在等待</translation>
    </message>
    <message>
        <source>%1 The %2 samples kept so far stay; the collection goes on when it is back, or press Finish now (Ctrl+Return) to fit them.</source>
        <translation>%1 目前保留的 %2 个样本仍然保留；设备恢复后采集继续，或按“立即完成”（Ctrl+Return）拟合这些样本。</translation>
    </message>
    <message>
        <source>Written into the device, not saved</source>
        <translation>已写入设备，但未保存</translation>
    </message>
    <message>
        <source>Unsaved work</source>
        <translation>未保存的工作</translation>
    </message>
    <message>
        <source>%1 puts this session away.</source>
        <translation>%1将收起本次会话。</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Discard (the device keeps it)</source>
        <translation>放弃（设备仍保留它）</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>放弃</translation>
    </message>
    <message>
        <source>Go on</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>%1: not done, the session stays on show.</source>
        <translation>%1：未执行，会话仍在显示。</translation>
    </message>
    <message>
        <source>Quitting</source>
        <translation>退出</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>No sessions folder is set (File → Bench settings).</source>
        <translation>未设置会话文件夹（文件 → 校准台设置）。</translation>
    </message>
    <message>
        <source>The sessions folder holds %1 MB, over its limit, with %2 unsaved sessions it does not remove: see File → Sessions….</source>
        <translation>会话文件夹占用 %1 MB，超过其上限，其中有 %2 个未保存的会话不会被删除：请查看“文件 → 会话…”。</translation>
    </message>
    <message>
        <source>The sessions folder&apos;s limit removed the %1 oldest saved sessions.</source>
        <translation>会话文件夹的上限删除了最早的 %1 个已保存会话。</translation>
    </message>
    <message>
        <source>Not written: %1.</source>
        <translation>未写入：%1。</translation>
    </message>
    <message>
        <source>The recording on show has no samples to plot here.</source>
        <translation>所显示的记录没有可在此绘制的样本。</translation>
    </message>
    <message>
        <source>No shake error: the recording on show has no pairs of samples a 1° turn apart.</source>
        <translation>无晃动误差：所显示的记录中没有相隔 1° 转动的样本对。</translation>
    </message>
    <message numerus="yes">
        <source> (only %n pair(s): too few for a ratio)</source>
        <translation>
            <numerusform>（只有 %n 对：太少，不给比值）</numerusform>
        </translation>
    </message>
    <message>
        <source>Not confirmed: </source>
        <translation>未确认：</translation>
    </message>
    <message>
        <source>Sent to the device, NOT confirmed — what it holds is not known: %1</source>
        <translation>已发送到设备，但未确认 — 设备保存了什么不得而知：%1</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation>统计</translation>
    </message>
    <message>
        <source>The shared history cannot be reached (%1): calibrations wait in this computer&apos;s queue and are sent when it is back.</source>
        <translation>无法连接共享校准历史（%1）：校准在本机队列中等待，恢复连接后再发送。</translation>
    </message>
    <message>
        <source>%1 waiting for the shared history</source>
        <translation>%1 条校准等待发送到共享校准历史</translation>
    </message>
    <message>
        <source>%1 calibrations sent to the shared history.</source>
        <translation>已将 %1 条校准发送到共享校准历史。</translation>
    </message>
    <message>
        <source>Not sent yet: %1</source>
        <translation>尚未发送：%1</translation>
    </message>
    <message>
        <source>not in the history: %1</source>
        <translation>未存入校准历史：%1</translation>
    </message>
    <message>
        <source>the shared history cannot be reached (%1): the calibration waits in this computer&apos;s queue (%2), and is sent when it is back</source>
        <translation>无法连接共享校准历史（%1）：该校准在本机队列中等待（%2），恢复连接后再发送</translation>
    </message>
    <message>
        <source>calibration %1 of %2 in the history</source>
        <translation>已存入校准历史（%2 的第 %1 号校准）</translation>
    </message>
    <message>
        <source>&amp;Line mode</source>
        <translation>流水线模式(&amp;L)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <source>One sensor after another: scan its id, turn it, and a PASS is saved (and certified, written) by the bench&apos;s policy</source>
        <translation>逐个校准传感器：扫描编号、转动传感器，通过后按校准台的策略自动保存（并生成校准证书、写入设备）</translation>
    </message>
    <message>
        <source>A recording is being calibrated: switch to line mode once it is done.</source>
        <translation>正在校准一条记录：完成后再切换到流水线模式。</translation>
    </message>
    <message>
        <source>Line mode</source>
        <translation>流水线模式</translation>
    </message>
    <message>
        <source>Line mode: scan a sensor id and Enter to start.</source>
        <translation>流水线模式：扫描传感器编号并按 Enter 开始。</translation>
    </message>
    <message>
        <source>Line mode off: %1 was not finished and is not counted; its session stays on show.</source>
        <translation>已退出流水线模式：%1 未完成，不计入统计；其会话仍保持显示。</translation>
    </message>
    <message>
        <source>%1 ignored: %2 is being calibrated. Finish it first (Finish now ends it, the gates as they stand).</source>
        <translation>已忽略 %1：正在校准 %2。请先完成它（“立即结束”按质量门限的当前状态结束）。</translation>
    </message>
    <message>
        <source>%1 ignored: the calibration of %2 is being written into the device; wait for its echo.</source>
        <translation>已忽略 %1：正在将 %2 的校准写入设备；请等待设备回显。</translation>
    </message>
    <message>
        <source>%1 ignored: %2 failed. Retry or Reject it first.</source>
        <translation>已忽略 %1：%2 未通过。请先重试或剔除。</translation>
    </message>
    <message>
        <source>%1 ignored: the PASS of %2 is not saved. Save it (Ctrl+S) or Retry it first.</source>
        <translation>已忽略 %1：%2 的通过结果尚未保存。请先保存（Ctrl+S）或重试。</translation>
    </message>
    <message>
        <source>No device is connected: nothing started. Connect the magnetometer (Device → Connect, or Ctrl+M for the simulated one), then scan %1 again.</source>
        <translation>未连接设备：未开始校准。请连接磁强计（设备 → 连接，或按 Ctrl+M 使用模拟磁强计），然后重新扫描 %1。</translation>
    </message>
    <message>
        <source>A recording is being calibrated: scan %1 again once it is done.</source>
        <translation>正在校准一条记录：完成后请重新扫描 %1。</translation>
    </message>
    <message>
        <source>The lot holds a control character: type it again.</source>
        <translation>批次中含有控制字符：请重新输入。</translation>
    </message>
    <message>
        <source>Starting sensor %1</source>
        <translation>开始校准传感器 %1</translation>
    </message>
    <message>
        <source>%1, attempt %2: turn the sensor through every direction, as the guidance on the left asks.</source>
        <translation>%1，第 %2 次尝试：请按左侧的引导，将传感器转过各个方向。</translation>
    </message>
    <message>
        <source>%1: turn the sensor through every direction, as the guidance on the left asks.</source>
        <translation>%1：请按左侧的引导，将传感器转过各个方向。</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3 · coverage %4 % · %5 min</source>
        <translation>第 %1 步（共 %2 步）：%3 · 覆盖率 %4 % · %5 分钟</translation>
    </message>
    <message>
        <source>The device is not connected: the collection waits for it (%1 min).</source>
        <translation>设备未连接：采集正在等待设备（已用时 %1 分钟）。</translation>
    </message>
    <message>
        <source>Scan the next sensor.</source>
        <translation>请扫描下一个传感器。</translation>
    </message>
    <message>
        <source>Scan or type the sensor id, then Enter.</source>
        <translation>扫描或输入传感器编号，然后按 Enter。</translation>
    </message>
    <message>
        <source>Connect the magnetometer first (Device → Connect, or Ctrl+M for the simulated one), then scan the sensor id.</source>
        <translation>请先连接磁强计（设备 → 连接，或按 Ctrl+M 使用模拟磁强计），然后扫描传感器编号。</translation>
    </message>
    <message>
        <source>no profiles folder is set (File → Bench settings → Line mode)</source>
        <translation>未设置校准配置文件的文件夹（文件 → 校准台设置 → 流水线模式）</translation>
    </message>
    <message>
        <source>the folder %1 cannot be made</source>
        <translation>无法创建文件夹 %1</translation>
    </message>
    <message>
        <source>The profile was NOT saved: %1. Save it with Ctrl+S, or Retry the sensor.</source>
        <translation>校准配置文件未能保存：%1。请按 Ctrl+S 保存，或重试该传感器。</translation>
    </message>
    <message>
        <source>The next id waits until %1 is saved.</source>
        <translation>保存 %1 之后才能扫描下一个编号。</translation>
    </message>
    <message>
        <source>Saved as %1.</source>
        <translation>已保存为 %1。</translation>
    </message>
    <message>
        <source>The raw data is kept in the sessions folder.</source>
        <translation>原始数据保留在会话文件夹中。</translation>
    </message>
    <message>
        <source>The certificate was NOT written: the folder %1 cannot be made.</source>
        <translation>校准证书未能写出：无法创建文件夹 %1。</translation>
    </message>
    <message>
        <source>Certificate: %1.</source>
        <translation>校准证书：%1。</translation>
    </message>
    <message>
        <source>The certificate was NOT written: %1</source>
        <translation>校准证书未能写出：%1</translation>
    </message>
    <message>
        <source>Writing the calibration into the device…</source>
        <translation>正在将校准写入设备…</translation>
    </message>
    <message>
        <source>NOT written into the device: %1</source>
        <translation>未写入设备：%1</translation>
    </message>
    <message>
        <source>Wait for the device&apos;s echo, then scan the next sensor.</source>
        <translation>请等待设备回显，然后扫描下一个传感器。</translation>
    </message>
    <message>
        <source>The device did NOT confirm the calibration of %1: check it (Write to device, Ctrl+U, tries again), then scan the next sensor.</source>
        <translation>设备未确认 %1 的校准：请检查（“写入设备”，Ctrl+U，可再试一次），然后扫描下一个传感器。</translation>
    </message>
    <message>
        <source>the fit failed: %1</source>
        <translation>拟合失败：%1</translation>
    </message>
    <message>
        <source>What to do: %1. Retry collects this sensor again; Reject puts it aside, recorded as rejected.</source>
        <translation>处理办法：%1。“重试”重新采集此传感器；“剔除”将其剔除并记为已剔除。</translation>
    </message>
    <message>
        <source>%1 failed: Retry or Reject it.</source>
        <translation>%1 未通过：请重试或剔除。</translation>
    </message>
    <message>
        <source>No device is connected: connect it, then Retry.</source>
        <translation>未连接设备：请连接后再重试。</translation>
    </message>
    <message>
        <source>%1 — rejected</source>
        <translation>%1 — 已剔除</translation>
    </message>
    <message>
        <source>Rejected: recorded in the history as rejected (%1).</source>
        <translation>已剔除：已在校准历史中记为已剔除（%1）。</translation>
    </message>
    <message>
        <source>Rejected and counted, but NOT recorded: %1. Its raw data stays in the sessions folder.</source>
        <translation>已剔除并计入统计，但未能记录：%1。其原始数据保留在会话文件夹中。</translation>
    </message>
    <message>
        <source>Saved %1; %2.</source>
        <translation>已保存 %1；%2。</translation>
    </message>
    <message>
        <source>The vehicle says: %1</source>
        <translation>飞行器报告：%1</translation>
    </message>
    <message>
        <source>A write into the vehicle is under way: change the connection once it has ended.</source>
        <translation>正在写入飞行器：请在写入结束后再更改连接。</translation>
    </message>
    <message>
        <source>This connection&apos;s calibration</source>
        <translation>本次连接的校准</translation>
    </message>
    <message>
        <source>No ArduPilot or PX4 vehicle has answered on %1 (%2): there is nothing to write the calibration into. Use File → Export for a parameter file instead.</source>
        <translation>%1 上没有 ArduPilot 或 PX4 飞行器应答（%2）：没有可写入校准的对象。请改用“文件 → 导出”生成参数文件。</translation>
    </message>
    <message>
        <source>The vehicle is not identified yet (%1): wait until its compass and device id are read.</source>
        <translation>尚未识别出飞行器（%1）：请等待读取其罗盘和设备 ID。</translation>
    </message>
    <message>
        <source>%1 (not read yet)</source>
        <translation>%1（尚未读取）</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 为 %2</translation>
    </message>
    <message>
        <source>%1 parameters go in by PARAM_SET, each proved by reading it back; if one is not confirmed, every parameter already sent is put back as it was.</source>
        <translation>%1 个参数通过 PARAM_SET 写入，每个都经回读验证；若有一个未确认，所有已发送的参数都会恢复原值。</translation>
    </message>
    <message>
        <source>Writing the calibration into %1…</source>
        <translation>正在将校准写入 %1…</translation>
    </message>
    <message>
        <source>NOT written into %1: %2</source>
        <translation>未写入 %1：%2</translation>
    </message>
    <message>
        <source>?</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <source>%1 %2 → %3 (read back %4)</source>
        <translation>%1 %2 → %3（回读 %4）</translation>
    </message>
    <message>
        <source>%1 %2 → %3 (read back %4, put back)</source>
        <translation>%1 %2 → %3（回读 %4，已恢复）</translation>
    </message>
    <message>
        <source>%1 %2 → %3 (read back %4, NOT put back)</source>
        <translation>%1 %2 → %3（回读 %4，未恢复）</translation>
    </message>
    <message>
        <source>Written into %1 and confirmed by read-back: %2.</source>
        <translation>已写入 %1 并经回读确认：%2。</translation>
    </message>
    <message>
        <source>NOT confirmed by %1: %2 Parameter by parameter: %3.</source>
        <translation>%1 未确认：%2 逐个参数：%3。</translation>
    </message>
    <message>
        <source>The vehicle&apos;s own |B| before: %1.</source>
        <translation>写入前飞行器自身的 |B|：%1。</translation>
    </message>
    <message>
        <source>After: %1.</source>
        <translation>写入后：%1。</translation>
    </message>
    <message>
        <source>After: measuring for %1 s…</source>
        <translation>写入后：正在测量 %1 秒…</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1；%2</translation>
    </message>
</context>
<context>
    <name>magbench::PaperView</name>
    <message>
        <source>The paper&apos;s sweep: total field, φ = 1° … 361°</source>
        <translation>论文的扫描：总场，φ = 1° … 361°</translation>
    </message>
    <message>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <source>φ (degrees)</source>
        <translation>φ（度）</translation>
    </message>
    <message>
        <source>Shake error at 1° steps (adjacent |ΔB|)</source>
        <translation>1° 步长的晃动误差（相邻 |ΔB|）</translation>
    </message>
    <message>
        <source>figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>MagBench</source>
        <translation>MagBench</translation>
    </message>
    <message>
        <source>the paper</source>
        <translation>论文</translation>
    </message>
    <message>
        <source>raw |Y|</source>
        <translation>原始 |Y|</translation>
    </message>
    <message>
        <source>corrected, Table-1 estimates</source>
        <translation>校正后（表 1 估计值）</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>原始</translation>
    </message>
</context>
<context>
    <name>magbench::ResultPanel</name>
    <message>
        <source>hard iron only (an offset per axis)</source>
        <translation>仅硬磁（每轴一个零偏）</translation>
    </message>
    <message>
        <source>an offset and a sensitivity per axis</source>
        <translation>每轴一个零偏和一个灵敏度</translation>
    </message>
    <message>
        <source>the paper&apos;s nine parameters: an offset and a sensitivity per axis, and the three angles by which the axes are not square</source>
        <translation>论文的九个参数：每轴一个零偏和一个灵敏度，以及三轴之间的三个非正交角</translation>
    </message>
    <message>
        <source>a full soft-iron matrix and an offset per axis</source>
        <translation>完整的软磁矩阵，加每轴一个零偏</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>1σ</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>meaning</source>
        <translation>含义</translation>
    </message>
    <message>
        <source>Details: model ladder, BIC, correlations, identifiability</source>
        <translation>详情：模型阶梯、BIC、相关系数、可辨识性</translation>
    </message>
    <message>
        <source>Show or hide how the model was chosen and how far each parameter can be trusted</source>
        <translation>显示或隐藏模型的选择过程，以及各参数的可信程度</translation>
    </message>
    <message>
        <source>Each parameter of the chosen model with its one-standard-deviation uncertainty (1σ)</source>
        <translation>所选模型的每个参数及其一倍标准差不确定度（1σ）</translation>
    </message>
    <message>
        <source>Every model fitted to the same samples, simplest first</source>
        <translation>用同一批样本拟合的每个模型，由简到繁</translation>
    </message>
    <message>
        <source>How strongly each pair of parameters trades off (±1: the data cannot tell them apart)</source>
        <translation>每对参数之间相互牵制的程度（±1：数据无法区分二者）</translation>
    </message>
    <message>
        <source>Model ladder</source>
        <translation>模型阶梯</translation>
    </message>
    <message>
        <source>Correlations</source>
        <translation>相关系数</translation>
    </message>
    <message>
        <source>How strongly two parameters trade off against each other: ±1 means the samples cannot tell them apart, 0 that each is found on its own. Amber above 0.5, red above 0.9.</source>
        <translation>两个参数相互牵制的程度：±1 表示样本无法区分二者，0 表示各自独立确定。大于 0.5 显示为琥珀色，大于 0.9 显示为红色。</translation>
    </message>
    <message>
        <source>Identifiability</source>
        <translation>可辨识性</translation>
    </message>
    <message>
        <source>Whether the orientations covered determine every parameter: the rank counts the parameters the samples fix independently, and a large correlation or σ says one is barely told apart.</source>
        <translation>已覆盖的姿态能否确定每个参数：秩是样本能独立确定的参数个数；相关系数或 σ 较大，说明某个参数几乎无法区分。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>No calibration</source>
        <translation>无校准</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>%1: this calibration is good to use.</source>
        <translation>%1：此校准可以使用。</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>%1: do not use this calibration yet — %2.</source>
        <translation>%1：暂不要使用此校准 — %2。</translation>
    </message>
    <message>
        <source>the verdict is FAIL</source>
        <translation>结论为未通过</translation>
    </message>
    <message>
        <source>Hard-iron offset</source>
        <translation>硬磁零偏</translation>
    </message>
    <message>
        <source>x %1, y %2, z %3</source>
        <translation>x %1，y %2，z %3</translation>
    </message>
    <message>
        <source>the sensor&apos;s own constant field (magnets, magnetised steel near it), subtracted from every reading</source>
        <translation>传感器自身的恒定磁场（附近的磁铁、磁化的钢件），从每个读数中减去</translation>
    </message>
    <message>
        <source>Soft-iron matrix</source>
        <translation>软磁矩阵</translation>
    </message>
    <message>
        <source>multiplies each reading after the offset: it evens out the axes&apos; sensitivities and squares up their angles (1 on the diagonal and 0 elsewhere would change nothing)</source>
        <translation>在减去零偏后乘以每个读数：它使各轴灵敏度一致，并校正轴间的非正交（对角线为 1、其余为 0 时不做任何改变）</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>磁场</translation>
    </message>
    <message>
        <source>the strength of the Earth&apos;s field at the bench; the corrected readings have this magnitude</source>
        <translation>校准台处的地磁场强度；校正后的读数具有此强度</translation>
    </message>
    <message>
        <source>assumed: no reference field was given, so the corrected readings are round but their absolute scale is not known</source>
        <translation>假定值：未给出参考磁场，因此校正后的读数落在球面上，但其绝对标度未知</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>how far the corrected readings stray from a perfect sphere (root mean square), %1 % of the field</source>
        <translation>校正后读数偏离理想球面的程度（均方根），为磁场的 %1 %</translation>
    </message>
    <message>
        <source>Coverage</source>
        <translation>覆盖率</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>of the directions around the sensor were reached by the readings (%1 % needed)</source>
        <translation>传感器周围的方向已被读数覆盖（需要 %1 %）</translation>
    </message>
    <message>
        <source>of the directions around the sensor were reached by the readings</source>
        <translation>传感器周围的方向已被读数覆盖</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>The paper&apos;s nine parameters</source>
        <translation>论文的九个参数</translation>
    </message>
    <message>
        <source>α, β, γ: the angles by which the axes are not square; kx, ky, kz: each axis&apos;s sensitivity (1 is exact); Qx, Qy, Qz: each axis&apos;s offset in nT. The 1σ column is the uncertainty (one standard deviation), in the same unit family: arcseconds (″) for the angles, parts per million for the sensitivities.</source>
        <translation>α、β、γ：三轴的非正交角；kx、ky、kz：各轴的灵敏度（1 为准确）；Qx、Qy、Qz：各轴的零偏，单位 nT。1σ 列为不确定度（一倍标准差），单位与数值同类：角度用角秒（″），灵敏度用百万分之一（ppm）。</translation>
    </message>
    <message>
        <source>Each parameter with its uncertainty (1σ, one standard deviation) in the same unit family; offsets in nT.</source>
        <translation>每个参数及其不确定度（1σ，一倍标准差），单位与数值同类；零偏单位为 nT。</translation>
    </message>
    <message>
        <source>undetermined</source>
        <translation>无法确定</translation>
    </message>
    <message>
        <source>assumed</source>
        <translation>假定</translation>
    </message>
    <message>
        <source>held</source>
        <translation>固定</translation>
    </message>
    <message>
        <source>± %1 (poorly determined)</source>
        <translation>± %1（难以确定）</translation>
    </message>
    <message>
        <source>± %1</source>
        <translation>± %1</translation>
    </message>
    <message>
        <source>model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>parameters</source>
        <translation>参数个数</translation>
    </message>
    <message>
        <source>rms (%1)</source>
        <translation>RMS (%1)</translation>
    </message>
    <message>
        <source>held out (%1)</source>
        <translation>留出 (%1)</translation>
    </message>
    <message>
        <source>BIC</source>
        <translation>BIC</translation>
    </message>
    <message>
        <source>plausible</source>
        <translation>合理</translation>
    </message>
    <message>
        <source>  ← recommended</source>
        <translation>  ← 推荐</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>否：%1</translation>
    </message>
    <message>
        <source>No fit yet.</source>
        <translation>尚无拟合。</translation>
    </message>
    <message>
        <source>Collect samples (or calibrate a recording) and the calibration shows here.</source>
        <translation>采集样本（或校准一条记录）后，校准结果显示在这里。</translation>
    </message>
    <message>
        <source>; </source>
        <translation>；</translation>
    </message>
    <message>
        <source>The parameters of %1</source>
        <translation>%1 的参数</translation>
    </message>
    <message>
        <source>Each model fitted to the same samples, simplest first, with equal weights and with weights balanced over orientations (each cell of field directions alike). rms: the residual left. Held out: each orientation region predicted by the fit without it, each region alike, which catches a model that only follows the noise; the lowest is recommended. BIC (Bayesian information criterion) weighs the residual against the number of parameters. Plausible: the model&apos;s field, offset and matrix pass their gates. %1 %2</source>
        <translation>每个模型都用同一组样本拟合，由简到繁，分别采用等权重和按姿态均衡的权重（每个磁场方向单元同权）。均方根：剩余残差。留出：每个姿态区域由不含该区域的拟合来预测，各区域同权，可识别只跟随噪声的模型；最低者为推荐。BIC（贝叶斯信息准则）在残差与参数个数之间权衡。合理：模型的磁场、零偏和矩阵均通过质量门限。%1 %2</translation>
    </message>
    <message>
        <source>weights</source>
        <translation>权重</translation>
    </message>
    <message>
        <source>balanced</source>
        <comment>weights balanced over orientations</comment>
        <translation>均衡</translation>
    </message>
    <message>
        <source>equal</source>
        <comment>equal weights</comment>
        <translation>等权</translation>
    </message>
    <message>
        <source>not converged</source>
        <translation>未收敛</translation>
    </message>
</context>
<context>
    <name>magbench::SessionsDialog</name>
    <message>
        <source>Open as recording</source>
        <translation>作为记录文件打开</translation>
    </message>
    <message>
        <source>Remove…</source>
        <translation>删除…</translation>
    </message>
    <message>
        <source>Sessions kept</source>
        <translation>保存的会话</translation>
    </message>
    <message>
        <source>Every live session&apos;s samples and bytes, as they arrived, in %1</source>
        <translation>每次实时会话到达时的样本和字节，保存在 %1</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>开始时间</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>大小</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>已保存</translation>
    </message>
    <message>
        <source> (this session)</source>
        <translation>（本次会话）</translation>
    </message>
    <message>
        <source>yes, sensor %1</source>
        <translation>是，传感器 %1</translation>
    </message>
    <message>
        <source>not saved</source>
        <translation>未保存</translation>
    </message>
    <message>
        <source>Remove session</source>
        <translation>删除会话</translation>
    </message>
    <message>
        <source>Remove the session of %1? Its profile (sensor %2) stays; its raw data goes.</source>
        <translation>删除 %1 的会话？其校准配置文件（传感器 %2）保留；原始数据将被删除。</translation>
    </message>
    <message>
        <source>Remove the session of %1? It was never saved: its raw data is all there is of it, and it goes for good.</source>
        <translation>删除 %1 的会话？它从未保存：原始数据就是它的全部，删除后将永远消失。</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>Not removed</source>
        <translation>未删除</translation>
    </message>
</context>
<context>
    <name>magbench::StatisticsPanel</name>
    <message>
        <source>Since</source>
        <translation>起始日期</translation>
    </message>
    <message>
        <source>lot</source>
        <translation>批次</translation>
    </message>
    <message>
        <source>day (UTC)</source>
        <translation>日期 (UTC)</translation>
    </message>
    <message>
        <source>calibrations</source>
        <translation>校准次数</translation>
    </message>
    <message>
        <source>sensors</source>
        <translation>传感器数</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>剔除</translation>
    </message>
    <message>
        <source>pass rate</source>
        <translation>通过率</translation>
    </message>
    <message>
        <source>gate</source>
        <translation>质量门限</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>min</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>门限值</translation>
    </message>
    <message>
        <source>Cpk</source>
        <translation>过程能力 Cpk</translation>
    </message>
    <message>
        <source>sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>last</source>
        <translation>上次校准</translation>
    </message>
    <message>
        <source>due</source>
        <translation>到期日</translation>
    </message>
    <message>
        <source>days left</source>
        <translation>剩余天数</translation>
    </message>
    <message>
        <source>status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>as found (nT)</source>
        <translation>校准前 (nT)</translation>
    </message>
    <message>
        <source>change</source>
        <translation>变化</translation>
    </message>
    <message>
        <source>Distribution</source>
        <translation>分布</translation>
    </message>
    <message>
        <source>value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>upper threshold</source>
        <translation>上门限值</translation>
    </message>
    <message>
        <source>No values to draw: choose a gate or parameter the calibrations carry</source>
        <translation>没有可绘制的数值：请选择校准中含有的质量门限或参数</translation>
    </message>
    <message>
        <source> days</source>
        <translation> 天</translation>
    </message>
    <message>
        <source>The production lot whose calibrations are counted</source>
        <translation>要统计其校准的生产批次</translation>
    </message>
    <message>
        <source>Count only the calibrations since this day (UTC); the sensors due are of the lot whatever the day</source>
        <translation>只统计自该日 (UTC) 起的校准；到期传感器不论日期，取该批次的全部传感器</translation>
    </message>
    <message>
        <source>Calibration interval: a sensor is due this many days after its last passing calibration (bench setting)</source>
        <translation>校准周期：传感器在最近一次通过的校准之后经过这么多天即到期（校准台设置）</translation>
    </message>
    <message>
        <source>The gate or parameter whose values the histogram draws</source>
        <translation>直方图所绘数值对应的质量门限或参数</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>重新加载</translation>
    </message>
    <message>
        <source>Read the history again (another bench may have saved into it)</source>
        <translation>重新读取校准历史（其他校准台可能已保存到其中）</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>批次</translation>
    </message>
    <message>
        <source>Interval</source>
        <translation>校准周期</translation>
    </message>
    <message>
        <source>Distribution of</source>
        <translation>查看分布</translation>
    </message>
    <message>
        <source>Sensors due within %1 days or overdue</source>
        <translation>%1 天内到期或已逾期的传感器</translation>
    </message>
    <message>
        <source>All lots</source>
        <translation>全部批次</translation>
    </message>
    <message>
        <source>(calibrations without a lot)</source>
        <translation>（无批次的校准）</translation>
    </message>
    <message>
        <source>History: %1. Warning: %2.</source>
        <translation>校准历史：%1。警告：%2。</translation>
    </message>
    <message>
        <source>History: %1</source>
        <translation>校准历史：%1</translation>
    </message>
    <message>
        <source>%1 calibrations of %2 sensors: %3 passed, %4 failed, %5 rejected; pass rate %6</source>
        <translation>%2 个传感器共 %1 次校准：%3 次通过，%4 次未通过，%5 次剔除；通过率 %6</translation>
    </message>
    <message>
        <source>(no lot)</source>
        <translation>（无批次）</translation>
    </message>
    <message>
        <source>all days</source>
        <translation>全部日期</translation>
    </message>
    <message>
        <source>mixed %1–%2</source>
        <translation>%1–%2 不等</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>gate: %1</source>
        <translation>质量门限：%1</translation>
    </message>
    <message>
        <source>parameter: %1</source>
        <translation>参数：%1</translation>
    </message>
    <message>
        <source>value (%1)</source>
        <translation>数值 (%1)</translation>
    </message>
    <message>
        <source>The first day (UTC) whose calibrations are counted</source>
        <translation>计入统计的第一天（UTC）</translation>
    </message>
    <message>
        <source>%1 (its threshold, %2, is far off to the side)</source>
        <translation>%1（其门限值 %2 远在图外）</translation>
    </message>
    <message>
        <source>%1 (dashed: the threshold)</source>
        <translation>%1（虚线：门限值）</translation>
    </message>
    <message>
        <source>%1 (the thresholds differ: see the table)</source>
        <translation>%1（各次门限值不同：见表）</translation>
    </message>
</context>
<context>
    <name>magbench::StepPicture</name>
    <message>
        <source>Picture of step %1</source>
        <translation>第 %1 步示意图</translation>
    </message>
</context>
<context>
    <name>magbench::VerdictBanner</name>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Put the verified profile away: back to the live fit</source>
        <translation>收起已验证的校准配置文件：回到实时拟合</translation>
    </message>
</context>
</TS>
