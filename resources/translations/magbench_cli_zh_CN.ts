<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>cli::apply</name>
    <message>
        <source>Corrects a recording with a calibration profile: writes t,x,y,z in nT.</source>
        <translation>用校准配置文件校正记录：写出 t,x,y,z，单位 nT。</translation>
    </message>
    <message>
        <source>The calibration profile.</source>
        <translation>校准配置文件。</translation>
    </message>
    <message>
        <source>The raw recording (x,y,z in the device&apos;s units).</source>
        <translation>原始记录（x,y,z，设备自身的单位）。</translation>
    </message>
    <message>
        <source>The raw units, if not those the profile was made from.</source>
        <translation>原始数据的单位（若与制作校准配置文件时的不同）。</translation>
    </message>
    <message>
        <source>UNITS</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>The corrected CSV to write (never the profile or the recording).</source>
        <translation>要写出的校正后 CSV（不能是校准配置文件或记录本身）。</translation>
    </message>
    <message>
        <source>apply needs PROFILE.json and FILE.csv</source>
        <translation>apply 需要 PROFILE.json 和 FILE.csv</translation>
    </message>
    <message>
        <source>apply needs --out OUT.csv</source>
        <translation>apply 需要 --out OUT.csv</translation>
    </message>
    <message>
        <source>corrected %1 samples to %2: mean |B| %3 nT, rms against %4 nT %5 nT</source>
        <translation>已将 %1 个样本校正并写入 %2：平均 |B| %3 nT，相对 %4 nT 的均方根 %5 nT</translation>
    </message>
</context>
<context>
    <name>cli::calibrate</name>
    <message>
        <source>x,y,z columns (a header naming them, or three bare numeric columns).</source>
        <translation>x,y,z 列（由表头命名，或三列纯数字）。</translation>
    </message>
    <message>
        <source>nT, uT, gauss, counts:NT_PER_COUNT or auto (guess).</source>
        <translation>nT、uT、gauss、counts:NT_PER_COUNT 或 auto（自动推测）。</translation>
    </message>
    <message>
        <source>UNITS</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>The field magnitude: NT, auto (unknown), wmm:LAT,LON,ALT_M,DATE, or column:NAME (a reference magnetometer&apos;s magnitude in nT, per sample, from the CSV).</source>
        <translation>磁场强度：NT、auto（未知）、wmm:LAT,LON,ALT_M,DATE，或 column:NAME（参考磁强计测得的强度，单位 nT，逐样本取自 CSV）。</translation>
    </message>
    <message>
        <source>FIELD</source>
        <translation>磁场</translation>
    </message>
    <message>
        <source>offset, scale, paper9, affine12 or auto (the ladder&apos;s choice).</source>
        <translation>offset、scale、paper9、affine12 或 auto（由模型阶梯选择）。</translation>
    </message>
    <message>
        <source>MODEL</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>none, huber or cauchy.</source>
        <translation>none、huber 或 cauchy。</translation>
    </message>
    <message>
        <source>LOSS</source>
        <translation>损失函数</translation>
    </message>
    <message>
        <source>Hold the offsets at these values (nT).</source>
        <translation>将零偏固定为这些值（nT）。</translation>
    </message>
    <message>
        <source>Fit the exact-angle projection (paper eq. 1) in paper9.</source>
        <translation>在 paper9 中拟合精确角度投影（论文式 1）。</translation>
    </message>
    <message>
        <source>The sensor&apos;s identifier for the profile (without one, a saved profile is not added to the history, which keeps calibrations by sensor).</source>
        <translation>写入校准配置文件的传感器标识（没有标识时，保存的校准配置文件不会加入校准历史，因为历史按传感器保存校准）。</translation>
    </message>
    <message>
        <source>Who calibrated, for the profile and the certificate.</source>
        <translation>校准人员，写入校准配置文件和校准证书。</translation>
    </message>
    <message>
        <source>NAME</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>SPEC</source>
        <translation>数据库</translation>
    </message>
    <message>
        <source>Print the profile object on stdout instead of the summary.</source>
        <translation>在标准输出上打印校准配置文件对象，而不是摘要。</translation>
    </message>
    <message>
        <source>Gate: least share of sphere cells reached (0–1).</source>
        <translation>门限：到达的球面单元的最小比例（0–1）。</translation>
    </message>
    <message>
        <source>SHARE</source>
        <translation>比例</translation>
    </message>
    <message>
        <source>Gate: largest residual rms (nT); default 2 % of the field.</source>
        <translation>门限：最大残差均方根（nT）；默认为磁场的 2 %。</translation>
    </message>
    <message>
        <source>Gate: plausible field (nT).</source>
        <translation>门限：合理的磁场范围（nT）。</translation>
    </message>
    <message>
        <source>Gate: largest plausible offset (nT).</source>
        <translation>门限：最大合理零偏（nT）。</translation>
    </message>
    <message>
        <source>Gate: largest condition number of the matrix.</source>
        <translation>门限：矩阵的最大条件数。</translation>
    </message>
    <message>
        <source>Gate: largest parameter correlation.</source>
        <translation>门限：参数间的最大相关系数。</translation>
    </message>
    <message>
        <source>Gate: least samples used.</source>
        <translation>门限：使用的最少样本数。</translation>
    </message>
    <message>
        <source>calibrate needs exactly one FILE.csv</source>
        <translation>calibrate 需要且仅需要一个 FILE.csv</translation>
    </message>
    <message>
        <source>--model &quot;%1&quot;: use offset, scale, paper9, affine12 or auto</source>
        <translation>--model &quot;%1&quot;：请使用 offset、scale、paper9、affine12 或 auto</translation>
    </message>
    <message>
        <source>--robust &quot;%1&quot;: use none, huber or cauchy</source>
        <translation>--robust &quot;%1&quot;：请使用 none、huber 或 cauchy</translation>
    </message>
    <message>
        <source>--fix-offset: %1</source>
        <translation>--fix-offset：%1</translation>
    </message>
    <message>
        <source>--field-range: %1</source>
        <translation>--field-range：%1</translation>
    </message>
    <message>
        <source>--field-range %1: give MIN,MAX with 0 &lt; MIN &lt; MAX (nT)</source>
        <translation>--field-range %1：请给出 MIN,MAX，且 0 &lt; MIN &lt; MAX（nT）</translation>
    </message>
    <message>
        <source>--units: %1</source>
        <translation>--units：%1</translation>
    </message>
    <message>
        <source>--field column: needs the column&apos;s name (column:NAME)</source>
        <translation>--field column: 需要列名（column:NAME）</translation>
    </message>
    <message>
        <source>--field: %1</source>
        <translation>--field：%1</translation>
    </message>
    <message>
        <source>History: calibration %1 of %2 in %3</source>
        <translation>校准历史：%2 的第 %1 号校准，存于 %3</translation>
    </message>
    <message>
        <source>note: the profile is saved, but not in the history: %1 (give --sensor-id)</source>
        <translation>注意：校准配置文件已保存，但未加入校准历史：%1（请给出 --sensor-id）</translation>
    </message>
    <message>
        <source>Profile written to %1</source>
        <translation>校准配置文件已写入 %1</translation>
    </message>
    <message>
        <source>Calibrates a hand-rotated magnetometer from its samples alone: only the field&apos;s magnitude is taken as constant.
Exit 0 when every gate passes, 3 when the calibration ran but a gate failed, 4 when the profile was written (--out) but could not be added to the history.</source>
        <translation>仅凭样本校准手动旋转的磁强计：只假定磁场强度不变。
全部质量门限通过时退出码为 0，校准已完成但有门限未通过时为 3，校准配置文件已写出（--out）但未能加入校准历史时为 4。</translation>
    </message>
    <message>
        <source>Write the calibration profile here (and add it to the history). It is never the recording itself, a history database or an existing profile: those are refused with the reason before anything runs (--force replaces a profile).</source>
        <translation>把校准配置文件写到这里（并加入校准历史）。它绝不能是记录本身、历史数据库或已有的校准配置文件：这些在运行前即被拒绝并说明原因（--force 覆盖校准配置文件）。</translation>
    </message>
    <message>
        <source>Replace an existing calibration profile at --out.</source>
        <translation>覆盖 --out 处已有的校准配置文件。</translation>
    </message>
    <message>
        <source>Do not add the saved profile to the history. Without it, a history that cannot be written (nor read) is an error: the profile is written, and the exit is 4.</source>
        <translation>不把保存的校准配置文件加入校准历史。不加此选项时，无法写入（或读取）的校准历史是一个错误：校准配置文件照常写出，退出码为 4。</translation>
    </message>
    <message>
        <source>--%1 holds a control character (a line end, an escape, a bidirectional override): give plain text</source>
        <translation>--%1 含有控制字符（换行、转义或双向覆盖字符）：请给出纯文本</translation>
    </message>
    <message>
        <source>the profile is written to %1, but it is not saved in the history: %2 (exit %3; add it later with magbench-cli history add %1)</source>
        <translation>校准配置文件已写入 %1，但未保存到校准历史：%2（退出码 %3；之后可用 magbench-cli history add %1 补加）</translation>
    </message>
    <message>
        <source>The magnetometer (docs/sensor-types.md): %1. The gates follow from its datasheet: the largest offset a quarter of its range, the residual five times its noise, the field within its range; a gate given above by name stays as given. Without it: the generic gates, and the summary says so.</source>
        <translation>磁力计型号（docs/sensor-types.md）：%1。门限取自其数据手册：最大零偏为量程的四分之一，残差为其噪声的五倍，磁场在量程之内；上面按名称给出的门限保持所给的值。不给出时：使用通用门限，摘要中会说明。</translation>
    </message>
    <message>
        <source>The full-scale range of --sensor-type fluxgate (nT).</source>
        <translation>--sensor-type fluxgate 的满量程（nT）。</translation>
    </message>
    <message>
        <source>--sensor-type &quot;%1&quot;: use one of %2</source>
        <translation>--sensor-type “%1”：请用 %2 之一</translation>
    </message>
    <message>
        <source>--sensor-type %1 needs its range: --range NT</source>
        <translation>--sensor-type %1 需要给出量程：--range NT</translation>
    </message>
    <message>
        <source>note: no as-found reading: %1</source>
        <translation>注意：没有校准前读数：%1</translation>
    </message>
    <message>
        <source>Gates: %1</source>
        <translation>门限：%1</translation>
    </message>
    <message>
        <source>The standard uncertainty (1σ, nT) of the field given by --field NT or column:NAME, as the operator states it: the reference line of the certificate&apos;s uncertainty budget (without it: &quot;not stated&quot;). A wmm: field has the WMM2025&apos;s own.</source>
        <translation>由 --field NT 或 column:NAME 给出的磁场的标准不确定度（1σ，nT），由操作员声明：即校准证书不确定度预算中的参考磁场一行（不给出时为“未给出”）。wmm: 磁场使用 WMM2025 自身的不确定度。</translation>
    </message>
    <message>
        <source>The history database: a SQLite file or postgresql://… (default: the bench settings&apos; history, else the user&apos;s data directory). A shared one that cannot be reached queues the calibration on this computer (history sync sends it).</source>
        <translation>校准历史数据库：SQLite 文件或 postgresql://…（默认：校准台设置中的校准历史，否则为用户数据目录）。共享的校准历史无法连接时，校准先在本机排队（由 history sync 发送）。</translation>
    </message>
    <message>
        <source>--field-uncertainty needs the field it is of: give --field NT (or column:NAME)</source>
        <translation>--field-uncertainty 需要与之对应的磁场：请给出 --field NT（或 column:NAME）</translation>
    </message>
    <message>
        <source>--field-uncertainty is for a field you give: a wmm: field has the WMM2025&apos;s own uncertainty (%1 nT); leave --field-uncertainty out</source>
        <translation>--field-uncertainty 只用于您给出的磁场：wmm: 磁场使用 WMM2025 自身的不确定度（%1 nT）；请去掉 --field-uncertainty</translation>
    </message>
    <message>
        <source>--field-uncertainty &quot;%1&quot;: give the field&apos;s standard uncertainty in nT, a number from 0 to %2</source>
        <translation>--field-uncertainty &quot;%1&quot;：请给出磁场的标准不确定度（nT），取值 0 至 %2</translation>
    </message>
    <message>
        <source>History: %1</source>
        <translation>校准历史：%1</translation>
    </message>
</context>
<context>
    <name>cli::demo</name>
    <message>
        <source>The main job without a window: the simulated magnetometer on a pty, a scripted operator who follows the guidance, the fit, the gates, a saved profile and a summary.</source>
        <translation>无窗口地完成主要作业：pty 上的模拟磁强计、按引导操作的脚本化操作员、拟合、质量门限、保存的校准配置文件和摘要。</translation>
    </message>
    <message>
        <source>The simulated device&apos;s wire format.</source>
        <translation>模拟设备的数据格式。</translation>
    </message>
    <message>
        <source>Samples per second.</source>
        <translation>每秒样本数。</translation>
    </message>
    <message>
        <source>How much faster than a hand the operator turns.</source>
        <translation>操作员转动比手快多少倍。</translation>
    </message>
    <message>
        <source>Give up after this long.</source>
        <translation>超过此时长则放弃。</translation>
    </message>
    <message>
        <source>Seed of the sensor&apos;s errors and noise.</source>
        <translation>传感器误差和噪声的种子。</translation>
    </message>
    <message>
        <source>--protocol &quot;%1&quot; is not a wire format MagBench knows</source>
        <translation>--protocol &quot;%1&quot; 不是 MagBench 认识的数据格式</translation>
    </message>
    <message>
        <source>Simulated %1 magnetometer on %2 (errors drawn from seed %3; reference field 50000 nT)</source>
        <translation>模拟 %1 磁强计位于 %2（误差由种子 %3 生成；参考磁场 50000 nT）</translation>
    </message>
    <message>
        <source>Decoding %1: %2</source>
        <translation>按 %1 解码：%2</translation>
    </message>
    <message>
        <source>Step %1/%2: %3. %4</source>
        <translation>步骤 %1/%2：%3。%4</translation>
    </message>
    <message>
        <source>%1 s: coverage %2 %, %3 accepted of %4, turning %5°/s, jitter %6 nT%7</source>
        <translation>%1 s：覆盖率 %2 %，已采纳 %3 / 已接收 %4，转速 %5°/s，抖动 %6 nT%7</translation>
    </message>
    <message>
        <source>no calibration: %1 samples accepted</source>
        <translation>未能校准：已采纳 %1 个样本</translation>
    </message>
    <message>
        <source>no calibration: %1</source>
        <translation>未能校准：%1</translation>
    </message>
    <message>
        <source>Every gate passes after %1 accepted samples.</source>
        <translation>采纳 %1 个样本后，所有质量门限均通过。</translation>
    </message>
    <message>
        <source>Gave up; the gates as they stand after %1 accepted samples.</source>
        <translation>已放弃；以下是采纳 %1 个样本后质量门限的现状。</translation>
    </message>
    <message>
        <source>given</source>
        <comment>the source of the reference field</comment>
        <translation>给定</translation>
    </message>
    <message>
        <source>Profile written to %1</source>
        <translation>校准配置文件已写入 %1</translation>
    </message>
    <message>
        <source>The simulated sensor&apos;s true errors: kx %1, ky %2, kz %3, offsets (%4, %5, %6) nT</source>
        <translation>模拟传感器的真实误差：kx %1，ky %2，kz %3，零偏 (%4, %5, %6) nT</translation>
    </message>
    <message>
        <source>Keep the session&apos;s raw data (every byte and sample) in a folder of its own under DIR, as the window does; the profile names it.</source>
        <translation>把本次会话的原始数据（每个字节和每个样本）保存在 DIR 下它自己的文件夹中，与窗口的做法相同；校准配置文件会注明它。</translation>
    </message>
    <message>
        <source>Session kept in %1</source>
        <translation>会话已保存在 %1</translation>
    </message>
    <message>
        <source>The profile to save (default: demo-profile.json, or the next free demo-profile_2.json … when it exists).</source>
        <translation>要保存的校准配置文件（默认：demo-profile.json；已存在时用下一个空闲的 demo-profile_2.json …）。</translation>
    </message>
</context>
<context>
    <name>cli::export</name>
    <message>
        <source>Writes a calibration profile in a firmware&apos;s own format.</source>
        <translation>以固件自身的格式写出校准配置文件。</translation>
    </message>
    <message>
        <source>The calibration profile.</source>
        <translation>校准配置文件。</translation>
    </message>
    <message>
        <source>motioncal (68-byte packet), ardupilot (.param), px4 (.params), c-header or json.</source>
        <translation>motioncal（68 字节数据包）、ardupilot（.param）、px4（.params）、c-header 或 json。</translation>
    </message>
    <message>
        <source>FORMAT</source>
        <translation>格式</translation>
    </message>
    <message>
        <source>The file to write (never the profile itself).</source>
        <translation>要写出的文件（不能是校准配置文件本身）。</translation>
    </message>
    <message>
        <source>ArduPilot compass 1..3 (default 1), PX4 magnetometer 0..3 (default 0).</source>
        <translation>ArduPilot 罗盘 1..3（默认 1），PX4 磁强计 0..3（默认 0）。</translation>
    </message>
    <message>
        <source>export needs one PROFILE.json</source>
        <translation>export 需要一个 PROFILE.json</translation>
    </message>
    <message>
        <source>export needs --out FILE</source>
        <translation>export 需要 --out FILE</translation>
    </message>
    <message>
        <source>--format must be one of %1</source>
        <translation>--format 须为以下之一：%1</translation>
    </message>
    <message>
        <source>--instance must be a whole number</source>
        <translation>--instance 须为整数</translation>
    </message>
    <message>
        <source>--device-id must be an unsigned 32-bit number</source>
        <translation>--device-id 须为 32 位无符号数</translation>
    </message>
    <message>
        <source>Written %1 (%2 bytes)</source>
        <translation>已写入 %1（%2 字节）</translation>
    </message>
    <message>
        <source>The compass&apos;s device id: PX4&apos;s CAL_MAGn_ID (needed for px4), ArduPilot&apos;s COMPASS_DEV_ID line. Default: the vehicle compass the profile was recorded from.</source>
        <translation>罗盘的设备 ID：PX4 的 CAL_MAGn_ID（px4 必需），ArduPilot 的 COMPASS_DEV_ID 行。默认：记录该校准配置文件时所用的飞行器罗盘。</translation>
    </message>
</context>
<context>
    <name>cli::fit-reference</name>
    <message>
        <source>Fits the paper&apos;s 9-parameter model to a recording that holds the true field vectors (columns x,y,z,ref_x,ref_y,ref_z, nT).</source>
        <translation>用论文的九参数模型拟合含真实磁场矢量的记录（列 x,y,z,ref_x,ref_y,ref_z，单位 nT）。</translation>
    </message>
    <message>
        <source>The recording.</source>
        <translation>记录文件。</translation>
    </message>
    <message>
        <source>Hold the offsets at these values (nT).</source>
        <translation>将零偏固定为这些值（nT）。</translation>
    </message>
    <message>
        <source>Fit the exact-angle projection (paper eq. 1).</source>
        <translation>拟合精确角度投影（论文式 1）。</translation>
    </message>
    <message>
        <source>Print one JSON object.</source>
        <translation>输出一个 JSON 对象。</translation>
    </message>
    <message>
        <source>fit-reference needs exactly one FILE.csv</source>
        <translation>fit-reference 需要且仅需要一个 FILE.csv</translation>
    </message>
    <message>
        <source>--fix-offset: %1</source>
        <translation>--fix-offset：%1</translation>
    </message>
    <message>
        <source>Reference-vector fit of %1</source>
        <translation>%1 的参考矢量拟合</translation>
    </message>
</context>
<context>
    <name>cli::history</name>
    <message>
        <source>PASS</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a calibration id (a positive whole number)</source>
        <translation>&quot;%1&quot; 不是校准编号（须为正整数）</translation>
    </message>
    <message>
        <source>no calibrations in the %1</source>
        <translation>%1 中没有校准</translation>
    </message>
    <message>
        <source>sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>calibrations</source>
        <translation>校准次数</translation>
    </message>
    <message>
        <source>last</source>
        <translation>最近一次</translation>
    </message>
    <message>
        <source>no calibrations of sensor &quot;%1&quot; in the %2</source>
        <translation>%2 中没有传感器 &quot;%1&quot; 的校准</translation>
    </message>
    <message>
        <source>id</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>created</source>
        <translation>创建时间</translation>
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
        <source>residual_nT</source>
        <translation>残差 nT</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>calibration %1 of sensor %2</source>
        <translation>传感器 %2 的第 %1 号校准</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <source>%1 nT rms</source>
        <translation>%1 nT（均方根）</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>参考磁场</translation>
    </message>
    <message>
        <source>units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>%1 (%2 nT each)</source>
        <translation>%1（每单位 %2 nT）</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>sigma</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>correction B = matrix * (raw_nT - offset_nT)</source>
        <translation>校正 B = matrix * (raw_nT - offset_nT)</translation>
    </message>
    <message>
        <source>offset %1 nT</source>
        <translation>零偏 %1 nT</translation>
    </message>
    <message>
        <source>calibrations %1 and %2 have no parameter in common</source>
        <translation>校准 %1 和 %2 没有共同的参数</translation>
    </message>
    <message>
        <source>calibration %1 against %2 (change in units of sqrt(σa² + σb²)):</source>
        <translation>校准 %1 相对于 %2（变化量以 sqrt(σa² + σb²) 为单位）：</translation>
    </message>
    <message>
        <source>change</source>
        <translation>变化</translation>
    </message>
    <message>
        <source>no calibration of sensor &quot;%1&quot; has a parameter &quot;%2&quot;; its parameters: %3</source>
        <translation>传感器 &quot;%1&quot; 的校准都没有参数 &quot;%2&quot;；其参数为：%3</translation>
    </message>
    <message>
        <source>%1 of %2, oldest first:</source>
        <translation>%2 的 %1，按时间从早到晚：</translation>
    </message>
    <message>
        <source>since first</source>
        <translation>相对第一次</translation>
    </message>
    <message>
        <source>SPEC</source>
        <translation>数据库</translation>
    </message>
    <message>
        <source>One JSON object on stdout.</source>
        <translation>在标准输出上输出一个 JSON 对象。</translation>
    </message>
    <message>
        <source>usage: magbench-cli %1 [--db SPEC] [--json]</source>
        <translation>用法：magbench-cli %1 [--db SPEC] [--json]</translation>
    </message>
    <message>
        <source>added calibration %1 of sensor %2 to the %3</source>
        <translation>已将传感器 %2 的第 %1 号校准加入 %3</translation>
    </message>
    <message>
        <source>%1 nT (%2)</source>
        <translation>%1 nT（%2）</translation>
    </message>
    <message>
        <source>warning: %1. %2</source>
        <translation>警告：%1。%2</translation>
    </message>
    <message>
        <source>Printed is what could still be read.</source>
        <translation>输出的是仍可读出的内容。</translation>
    </message>
    <message>
        <source>Printed above is what the check found.</source>
        <translation>上面输出的是检查发现的问题。</translation>
    </message>
    <message>
        <source>backed up the %1 to %2</source>
        <translation>已把%1备份到 %2</translation>
    </message>
    <message>
        <source>The copy holds what could still be read.</source>
        <translation>副本包含仍可读出的内容。</translation>
    </message>
    <message>
        <source>calibration %1 of sensor %2 is already in the history (the %3): nothing added</source>
        <translation>传感器 %2 的校准 %1 已在校准历史中（%3）：未添加任何内容</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>已判废</translation>
    </message>
    <message>
        <source>as_found_nT</source>
        <translation>校准前 nT</translation>
    </message>
    <message>
        <source>lot</source>
        <translation>批次</translation>
    </message>
    <message>
        <source>bench</source>
        <translation>校准台</translation>
    </message>
    <message>
        <source>The calibration history database.
  sensors                every sensor, with its number of calibrations and the last
  list SENSOR            a sensor&apos;s calibrations, oldest first
  show ID                one stored calibration (--json: the profile itself)
  compare ID1 ID2        the change of every parameter from ID1 to ID2, in σ
  drift SENSOR PARAM     one parameter of a sensor over time
  add PROFILE.json…      store profiles that calibrate --out wrote (a profile
                         already stored is not stored again; a shared history
                         that cannot be reached queues them on this computer)
  sync                   send what waits in the queue to the shared history
  check                  SQLite&apos;s integrity check of the database: ok, or the damage
  backup FILE            copy the SQLite database, while in use, into a new FILE
  stats                  per lot and day, each gate with its Cpk, each parameter,
                         the sensors due (--lot, --since, --until, --interval-days)
Exit 0 when done, 1 on an error, 2 for a wrong command line, 4 when the SQLite file is
damaged: nothing is written to it, and a read prints what could still be read with a
warning on stderr.</source>
        <translation>校准历史数据库。
  sensors                所有传感器，及其校准次数和最近一次校准
  list SENSOR            某个传感器的各次校准，按时间从早到晚
  show ID                一次已保存的校准（--json：校准配置文件本身）
  compare ID1 ID2        从 ID1 到 ID2 每个参数的变化，以 σ 为单位
  drift SENSOR PARAM     某个传感器的一个参数随时间的变化
  add PROFILE.json…      保存 calibrate --out 写出的校准配置文件（已保存的
                         不会重复保存；共享校准历史无法连接时先在本机排队）
  sync                   把队列中等待的校准发送到共享校准历史
  check                  SQLite 对数据库的完整性检查：ok，或损坏之处
  backup FILE            在使用中把 SQLite 数据库复制到新文件 FILE
  stats                  按批次和日期统计：各质量门限及其 Cpk、各参数、
                         到期的传感器（--lot、--since、--until、--interval-days）
退出码：完成为 0，出错为 1，命令行有误为 2，SQLite 文件损坏时为 4：不会向其
写入任何内容，读取时输出仍可读出的内容，并在标准错误上给出警告。</translation>
    </message>
    <message>
        <source>sensors, list, show, compare, drift, add, sync, check, backup or stats.</source>
        <translation>sensors、list、show、compare、drift、add、sync、check、backup 或 stats。</translation>
    </message>
    <message>
        <source>The database: an SQLite file or postgresql://user[:password]@host:port/dbname[?host=/socket/dir&amp;…] (default: the bench settings&apos; history, else %1).</source>
        <translation>数据库：SQLite 文件或 postgresql://user[:password]@host:port/dbname[?host=/socket/dir&amp;…]（默认：校准台设置中的校准历史，否则为 %1）。</translation>
    </message>
    <message>
        <source>history needs an action: sensors, list, show, compare, drift, add, sync, check, backup or stats (see --help)</source>
        <translation>history 需要一个操作：sensors、list、show、compare、drift、add、sync、check、backup 或 stats（见 --help）</translation>
    </message>
    <message>
        <source>unknown history action &quot;%1&quot;: sensors, list, show, compare, drift, add, sync, check, backup or stats</source>
        <translation>未知的 history 操作 &quot;%1&quot;：可用 sensors、list、show、compare、drift、add、sync、check、backup 或 stats</translation>
    </message>
    <message>
        <source>The bench&apos;s name, filed with the calibration (default: the bench settings&apos;).</source>
        <translation>校准台名称，随校准一起归档（默认：校准台设置中的名称）。</translation>
    </message>
    <message>
        <source>NAME</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>The production lot of the sensor, for the lot&apos;s statistics (history stats --lot).</source>
        <translation>传感器的生产批次，用于该批次的统计（history stats --lot）。</translation>
    </message>
    <message>
        <source>LOT</source>
        <translation>批次</translation>
    </message>
    <message>
        <source>--%1 must be plain text of at most 200 characters, without control characters</source>
        <translation>--%1 必须是不超过 200 个字符的纯文本，不含控制字符</translation>
    </message>
    <message>
        <source>the shared history cannot be reached (%1): calibration of %2 queued on this computer, %3 waiting (magbench-cli history sync sends them)</source>
        <translation>无法连接共享校准历史（%1）：%2 的校准已在本机排队，共 %3 个等待发送（由 magbench-cli history sync 发送）</translation>
    </message>
    <message>
        <source>%1 is this computer&apos;s history: it has no queue; sync sends what waits for a shared (postgresql://) history</source>
        <translation>%1 是本机的校准历史，没有队列；sync 只发送等待写入共享（postgresql://）校准历史的校准</translation>
    </message>
    <message>
        <source>sent %1, already in the shared history %2, waiting %3 (queue %4)</source>
        <translation>已发送 %1 个，已在共享校准历史中 %2 个，仍在等待 %3 个（队列 %4）</translation>
    </message>
    <message>
        <source>%1 still waiting for the shared history: %2</source>
        <translation>仍有 %1 个在等待写入共享校准历史：%2</translation>
    </message>
    <message>
        <source>--%1 &quot;%2&quot; is not a date: give the UTC day as YYYY-MM-DD, e.g. 2026-06-01</source>
        <translation>--%1 &quot;%2&quot; 不是日期：请按 YYYY-MM-DD 给出 UTC 日期，例如 2026-06-01</translation>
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
        <source>unjudged</source>
        <translation>未评定</translation>
    </message>
    <message>
        <source>pass rate</source>
        <translation>通过率</translation>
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
        <source>calibrations without a lot</source>
        <translation>无批次的校准</translation>
    </message>
    <message>
        <source>lot %1</source>
        <translation>批次 %1</translation>
    </message>
    <message>
        <source>since %1</source>
        <translation>自 %1 起</translation>
    </message>
    <message>
        <source>until %1</source>
        <translation>截至 %1</translation>
    </message>
    <message>
        <source>Statistics of the %1%2</source>
        <translation>统计：%1%2</translation>
    </message>
    <message>
        <source>%1 calibrations of %2 sensors: %3 passed, %4 failed, %5 rejected, %6 without a verdict; pass rate %7 (passed of those with an outcome)</source>
        <translation>%2 个传感器共 %1 次校准：%3 次通过，%4 次未通过，%5 次判废，%6 次无结论；通过率 %7（通过数占有结果者的比例）</translation>
    </message>
    <message>
        <source>(no lot)</source>
        <translation>（无批次）</translation>
    </message>
    <message>
        <source>Per lot:</source>
        <translation>按批次：</translation>
    </message>
    <message>
        <source>Per lot and day (UTC):</source>
        <translation>按批次和日期（UTC）：</translation>
    </message>
    <message>
        <source>day</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Gates (Cpk: the margin to the threshold over 3σ; below %1: not capable; with mixed thresholds, of each calibration&apos;s margin to its own):</source>
        <translation>质量门限（Cpk：到门限值的裕量除以 3σ；低于 %1：能力不足；门限值不一时，按每次校准到其自身门限值的裕量计算）：</translation>
    </message>
    <message>
        <source>gate</source>
        <translation>门限</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>单位</translation>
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
        <translation>最小</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>门限值</translation>
    </message>
    <message>
        <source>Cpk</source>
        <translation>Cpk</translation>
    </message>
    <message>
        <source>Parameters:</source>
        <translation>参数：</translation>
    </message>
    <message>
        <source>Sensors (interval %1 days, judged on %2): %3 in date, %4 due within %5 days, %6 overdue, %7 never passed, %8 rejected</source>
        <translation>传感器（校准周期 %1 天，按 %2 判定）：%3 个在有效期内，%4 个将在 %5 天内到期，%6 个已逾期，%7 个从未通过，%8 个已判废</translation>
    </message>
    <message>
        <source>No sensor is due within %1 days or overdue.</source>
        <translation>没有传感器将在 %1 天内到期或已逾期。</translation>
    </message>
    <message>
        <source>Due within %1 days or overdue (as found: residual in nT with the previous calibration, oldest first; change: the largest parameter change between the last two, in σ):</source>
        <translation>将在 %1 天内到期或已逾期（校准前：用上一次校准得到的残差，单位 nT，按时间从早到晚；变化：最近两次校准之间最大的参数变化，单位 σ）：</translation>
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
        <source>as found</source>
        <translation>校准前</translation>
    </message>
    <message>
        <source>stats: only this production lot (&quot;&quot; for the calibrations without one).</source>
        <translation>stats：只统计此生产批次（&quot;&quot; 表示无批次的校准）。</translation>
    </message>
    <message>
        <source>stats: only calibrations on or after this UTC day.</source>
        <translation>stats：只统计此 UTC 日期当天及之后的校准。</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>YYYY-MM-DD</translation>
    </message>
    <message>
        <source>stats: only calibrations on or before this UTC day.</source>
        <translation>stats：只统计此 UTC 日期当天及之前的校准。</translation>
    </message>
    <message>
        <source>stats: days from a sensor&apos;s last passing calibration to its next (default: the bench setting bench/dueDays, else 365).</source>
        <translation>stats：从传感器最近一次通过的校准到下一次校准的天数（默认：校准台设置 bench/dueDays，否则为 365）。</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>stats: judge due dates as on this UTC day (default: today).</source>
        <translation>stats：以此 UTC 日期为准判定是否到期（默认：今天）。</translation>
    </message>
    <message>
        <source>%1 belongs to history stats only, not to history %2</source>
        <translation>%1 只用于 history stats，不能用于 history %2</translation>
    </message>
    <message>
        <source>--interval-days &quot;%1&quot; is not a calibration interval: give a whole number of days from 1 to 36500, e.g. 365</source>
        <translation>--interval-days &quot;%1&quot; 不是有效的校准周期：请给出 1 至 36500 之间的整数天数，例如 365</translation>
    </message>
    <message>
        <source>warning: %1. Printed is what could still be read.</source>
        <translation>警告：%1。输出的是仍可读出的内容。</translation>
    </message>
    <message>
        <source>(every sensor of the lot, whatever the period: a due date is of the sensor&apos;s whole history)</source>
        <translation>（该批次的每个传感器，不论时段：到期日按传感器的全部校准历史计算）</translation>
    </message>
</context>
<context>
    <name>cli::line</name>
    <message>
        <source>--policy %1: cannot be read</source>
        <translation>--policy %1：无法读取</translation>
    </message>
    <message>
        <source>The bench line, headless: sensor ids come on stdin, one a line (a barcode scanner types them with Enter); for each, the guided collection runs on the connected device until every gate passes (or --seconds runs out: a FAIL), the profile is saved in --out-dir as ID_DATE.json, the session&apos;s raw data kept, the calibration filed in the history with its as-found reading, and one JSON line printed: the id, the verdict, as found, as left, the files written. Nothing is written into the device. At the end of stdin the shift&apos;s counters go to stderr. Exit 0 when every sensor passed, 3 when one failed, 1 on an error.</source>
        <translation>无界面的校准流水线：传感器标识从标准输入读入，每行一个（条码扫描枪输入后按回车）；对每个传感器，在所连接的设备上进行引导式采集，直到所有门限通过（或 --seconds 用完：未通过），校准配置文件以 ID_日期.json 保存在 --out-dir 中，会话的原始数据被保留，校准连同校准前读数存入校准历史，并打印一行 JSON：标识、判定、校准前、校准后、写出的文件。不向设备写入任何内容。标准输入结束时，本班的计数输出到标准错误。退出码 0 所有传感器通过，3 有传感器未通过，1 出错。</translation>
    </message>
    <message>
        <source>The device&apos;s port.</source>
        <translation>设备的端口。</translation>
    </message>
    <message>
        <source>Baud rate.</source>
        <translation>波特率。</translation>
    </message>
    <message>
        <source>The reference field (nT); default: unknown.</source>
        <translation>参考磁场（nT）；默认：未知。</translation>
    </message>
    <message>
        <source>The magnetometer (docs/sensor-types.md).</source>
        <translation>磁力计型号（docs/sensor-types.md）。</translation>
    </message>
    <message>
        <source>The full-scale range of --sensor-type fluxgate (nT).</source>
        <translation>--sensor-type fluxgate 的满量程（nT）。</translation>
    </message>
    <message>
        <source>Who calibrates.</source>
        <translation>校准人员。</translation>
    </message>
    <message>
        <source>The history database (default: the user&apos;s data directory).</source>
        <translation>校准历史数据库（默认：用户数据目录）。</translation>
    </message>
    <message>
        <source>Do not use the history.</source>
        <translation>不使用校准历史。</translation>
    </message>
    <message>
        <source>Where the profiles go (default: here).</source>
        <translation>校准配置文件的存放位置（默认：当前目录）。</translation>
    </message>
    <message>
        <source>Where each sensor&apos;s raw data is kept (default: the window&apos;s sessions folder).</source>
        <translation>每个传感器原始数据的保存位置（默认：窗口的会话文件夹）。</translation>
    </message>
    <message>
        <source>Give up on a sensor after this long: its gates as they stand (a FAIL, or a PASS if they pass).</source>
        <translation>超过此时长就放弃该传感器：按当时的门限判定（未通过，或者若门限已通过则为通过）。</translation>
    </message>
    <message>
        <source>line needs --port PATH</source>
        <translation>line 需要 --port PATH</translation>
    </message>
    <message>
        <source>--operator holds a control character</source>
        <translation>--operator 含有控制字符</translation>
    </message>
    <message>
        <source>--out-dir %1: cannot be created</source>
        <translation>--out-dir %1：无法创建</translation>
    </message>
    <message>
        <source>Line on %1; gates: %2. Scan or type a sensor id and Enter; end of input ends the shift.</source>
        <translation>流水线在 %1 上；门限：%2。扫描或输入传感器标识并按回车；输入结束即本班结束。</translation>
    </message>
    <message>
        <source>Sensor %1: turn it through every direction</source>
        <translation>传感器 %1：把它转向各个方向</translation>
    </message>
    <message>
        <source>Shift: %1 sensors, %2 passed, %3 failed; median %4 min per sensor</source>
        <translation>本班：%1 个传感器，%2 个通过，%3 个未通过；每个传感器用时中位数 %4 分钟</translation>
    </message>
    <message>
        <source>--policy %1: %2</source>
        <translation>--policy %1：%2</translation>
    </message>
    <message>
        <source>--policy: the certificate folder %1 cannot be created</source>
        <translation>--policy：无法创建校准证书文件夹 %1</translation>
    </message>
    <message>
        <source>the shared history cannot be reached (%1): each calibration is queued on this computer, and no as-found reading is made</source>
        <translation>无法连接共享校准历史（%1）：每次校准都先在本机排队，且不做校准前读数</translation>
    </message>
    <message>
        <source>What else a PASS does (JSON): {&quot;certificate&quot;: true} writes its certificate beside the profile (or in &quot;certificate_dir&quot;: &quot;DIR&quot;; &quot;decision_rule&quot;: &quot;guarded&quot; judges it with guarded acceptance), {&quot;write_device&quot;: true} writes the calibration into the device, confirmed by its echo.</source>
        <translation>每次通过后还要做什么（JSON）：{&quot;certificate&quot;: true} 在校准配置文件旁写出校准证书（或写入 &quot;certificate_dir&quot;: &quot;DIR&quot;；&quot;decision_rule&quot;: &quot;guarded&quot; 按保护带接受判定），{&quot;write_device&quot;: true} 把校准写入设备，以设备的回显确认。</translation>
    </message>
</context>
<context>
    <name>cli::main</name>
    <message>
        <source>--lang needs one of: %1</source>
        <translation>--lang 须为以下之一：%1</translation>
    </message>
    <message>
        <source>%1; English it is</source>
        <translation>%1；改用英文</translation>
    </message>
    <message>
        <source>reproduce section 2 of the paper (--json for one JSON object)</source>
        <translation>复现论文第 2 节（--json 输出一个 JSON 对象）</translation>
    </message>
    <message>
        <source>write a simulated recording (t,x,y,z,ref_x,ref_y,ref_z in nT)</source>
        <translation>写出一份模拟记录（t,x,y,z,ref_x,ref_y,ref_z，单位 nT）</translation>
    </message>
    <message>
        <source>fit the paper&apos;s 9-parameter model to a recording with true field vectors</source>
        <translation>用论文的九参数模型拟合含真实磁场矢量的记录</translation>
    </message>
    <message>
        <source>calibrate a hand-rotated sensor from its recording alone (a profile)</source>
        <translation>仅凭手动旋转传感器的记录进行校准（得到校准配置文件）</translation>
    </message>
    <message>
        <source>apply a profile to a recording</source>
        <translation>将校准配置文件应用于记录</translation>
    </message>
    <message>
        <source>the paper&apos;s shake error of a recording, raw and corrected</source>
        <translation>记录的晃动误差（论文定义），原始与校正后</translation>
    </message>
    <message>
        <source>the whole bench job on the simulated magnetometer, headless</source>
        <translation>在模拟磁强计上无界面地完成整个校准台作业</translation>
    </message>
    <message>
        <source>the simulated magnetometer on a pty, speaking a real wire format</source>
        <translation>在 pty 上运行模拟磁强计，使用真实的数据格式</translation>
    </message>
    <message>
        <source>record a serial port: samples and every byte</source>
        <translation>记录串口：样本及每个字节</translation>
    </message>
    <message>
        <source>list the serial ports</source>
        <translation>列出串口</translation>
    </message>
    <message>
        <source>a profile for a firmware: motioncal, ardupilot, px4, c-header, json</source>
        <translation>将校准配置文件导出为固件格式：motioncal、ardupilot、px4、c-header、json</translation>
    </message>
    <message>
        <source>write a profile into a MotionCal-protocol device, confirmed by its echo</source>
        <translation>将校准配置文件写入 MotionCal 协议设备，并由其回显确认</translation>
    </message>
    <message>
        <source>the calibration certificate of a profile as PDF (and page images)</source>
        <translation>校准配置文件的校准证书，输出为 PDF（及页面图像）</translation>
    </message>
    <message>
        <source>the calibration history database: sensors, list, show, compare, drift, add</source>
        <translation>校准历史数据库：sensors、list、show、compare、drift、add</translation>
    </message>
    <message>
        <source>usage: magbench-cli COMMAND [options]</source>
        <translation>用法：magbench-cli COMMAND [选项]</translation>
    </message>
    <message>
        <source>commands:</source>
        <translation>命令：</translation>
    </message>
    <message>
        <source>every command takes --lang en|zh_CN: the language of its text (default: the system&apos;s)</source>
        <translation>每个命令都接受 --lang en|zh_CN：输出文字的语言（默认：系统语言）</translation>
    </message>
    <message>
        <source>&apos;magbench-cli COMMAND --help&apos; shows a command&apos;s options.</source>
        <translation>&apos;magbench-cli COMMAND --help&apos; 显示命令的选项。</translation>
    </message>
    <message>
        <source>unknown command &quot;%1&quot;
%2</source>
        <translation>未知命令 &quot;%1&quot;
%2</translation>
    </message>
    <message>
        <source>the bench line: sensor ids on stdin, one calibration each, a JSON line per sensor</source>
        <translation>校准流水线：从标准输入读入传感器标识，每个校准一次，每个传感器输出一行 JSON</translation>
    </message>
</context>
<context>
    <name>cli::paper</name>
    <message>
        <source>paper</source>
        <comment>the column of the paper&apos;s figures</comment>
        <translation>论文</translation>
    </message>
    <message>
        <source>MagBench reproduction of the paper&apos;s section 2</source>
        <translation>MagBench 对论文第 2 节的复现</translation>
    </message>
    <message>
        <source>(field 50 000 nT at 43° inclination, noise-free; sweep φ = 1° to 361°)</source>
        <translation>（磁场 50 000 nT，地磁倾角 43°，无噪声；扫描 φ = 1° 至 361°）</translation>
    </message>
    <message>
        <source>Table 1: reference-vector fit of the 1° sweep, offsets held at the zero-offset device&apos;s values</source>
        <translation>表 1：1° 扫描的参考矢量拟合，零偏固定为零偏器件的值</translation>
    </message>
    <message>
        <source>The same fit with the offsets free</source>
        <translation>同一拟合，零偏不固定</translation>
    </message>
    <message>
        <source>Reproduces section 2 of the paper: raw and corrected sweeps, shake error, the Table-1 fit and its identifiability.</source>
        <translation>复现论文第 2 节：原始与校正后的扫描、晃动误差、表 1 的拟合及其可辨识性。</translation>
    </message>
    <message>
        <source>Print one JSON object.</source>
        <translation>输出一个 JSON 对象。</translation>
    </message>
    <message>
        <source>paper takes no file arguments</source>
        <translation>paper 不接受文件参数</translation>
    </message>
    <message>
        <source>the Table-1 fit failed: %1</source>
        <translation>表 1 的拟合失败：%1</translation>
    </message>
</context>
<context>
    <name>cli::ports</name>
    <message>
        <source>Lists the serial ports the system knows. Any other path (a pty, a symlink) can be given to record --port as it is.</source>
        <translation>列出系统已知的串口。其他任何路径（pty、符号链接）都可以原样传给 record --port。</translation>
    </message>
    <message>
        <source>no serial ports found (a USB adapter not plugged in? a pty path can still be given by hand)</source>
        <translation>未找到串口（USB 转接器未插上？仍可手动给出 pty 路径）</translation>
    </message>
</context>
<context>
    <name>cli::record</name>
    <message>
        <source>Records from a serial port: decoded samples to FILE.csv (t,x,y,z in nT, then the raw numbers) and every byte to FILE.csv.bytes, flushed as they arrive. Exit 0 with samples, 1 when none were recorded (the reason is said), 2 usage.</source>
        <translation>记录串口数据：解码后的样本写入 FILE.csv（t,x,y,z，单位 nT，然后是原始数值），每个字节写入 FILE.csv.bytes，随到随写。退出码：有样本为 0，未记录到样本为 1（会说明原因），用法错误为 2。</translation>
    </message>
    <message>
        <source>The port: /dev/ttyUSB0, a pty, … (magbench-cli ports lists them)</source>
        <translation>串口：/dev/ttyUSB0、pty 等（magbench-cli ports 可列出）</translation>
    </message>
    <message>
        <source>PATH</source>
        <translation>路径</translation>
    </message>
    <message>
        <source>Baud rate, or auto (try the usual rates until the format is recognised).</source>
        <translation>波特率，或 auto（依次尝试常用波特率，直到识别出数据格式）。</translation>
    </message>
    <message>
        <source>Stop after this long, up to 2 000 000 s (default: until Ctrl-C).</source>
        <translation>运行此时长后停止，最长 2 000 000 s（默认：直到按下 Ctrl-C）。</translation>
    </message>
    <message>
        <source>The recording to write.</source>
        <translation>要写出的记录。</translation>
    </message>
    <message>
        <source>record needs --port PATH and --out FILE.csv</source>
        <translation>record 需要 --port PATH 和 --out FILE.csv</translation>
    </message>
    <message>
        <source>%1 (magbench-cli ports lists the ports there are)</source>
        <translation>%1（magbench-cli ports 可列出现有串口）</translation>
    </message>
    <message>
        <source>receiving %1</source>
        <translation>正在接收 %1</translation>
    </message>
    <message>
        <source>decoding %1 (%2)</source>
        <translation>按 %1 解码（%2）</translation>
    </message>
    <message>
        <source>received %1 samples, but %2 could not be written: %3</source>
        <translation>已接收 %1 个样本，但无法写入 %2：%3</translation>
    </message>
    <message>
        <source>format not recognised</source>
        <translation>未识别的数据格式</translation>
    </message>
    <message>
        <source>recorded %1 samples (%2) from %3 bytes to %4; %5</source>
        <translation>已从 %3 字节中记录 %1 个样本（%2）到 %4；%5</translation>
    </message>
    <message>
        <source>recorded %1 samples (%2) from %3 bytes; %4</source>
        <translation>已从 %3 字节中记录 %1 个样本（%2）；%4</translation>
    </message>
    <message>
        <source>no sample: nothing arrived from %1. Is the device on and sending? Check the cable and the baud rate (--baud).</source>
        <translation>没有样本：未从 %1 收到任何数据。设备是否已开启并在发送？请检查线缆和波特率（--baud）。</translation>
    </message>
    <message>
        <source>no sample: %1</source>
        <translation>没有样本：%1</translation>
    </message>
    <message>
        <source>%1 bytes arrived but none decoded. Check the baud rate (--baud) and the format (--protocol).</source>
        <translation>收到 %1 字节，但均无法解码。请检查波特率（--baud）和数据格式（--protocol）。</translation>
    </message>
    <message>
        <source>auto, motioncal, uni, hmr2300-ascii, hmr2300-binary, mavlink or csv.</source>
        <translation>auto、motioncal、uni、hmr2300-ascii、hmr2300-binary、mavlink 或 csv。</translation>
    </message>
    <message>
        <source>--protocol &quot;%1&quot;: use auto or one of motioncal, uni, hmr2300-ascii, hmr2300-binary, mavlink, csv</source>
        <translation>--protocol &quot;%1&quot;：请使用 auto 或 motioncal、uni、hmr2300-ascii、hmr2300-binary、mavlink、csv 之一</translation>
    </message>
    <message>
        <source>%1; the vehicle&apos;s compasses: %2</source>
        <translation>%1；飞行器的罗盘：%2</translation>
    </message>
</context>
<context>
    <name>cli::report</name>
    <message>
        <source>Writes the calibration certificate of a profile as an A4 PDF: the parameters ± σ, the gates and the verdict, and, with the recording, the total field, the shake error and the coverage map.</source>
        <translation>将校准配置文件的校准证书写为 A4 PDF：参数 ± σ、质量门限和结论；若有记录，还包括总场、晃动误差和覆盖图。</translation>
    </message>
    <message>
        <source>--lang en|zh_CN chooses the certificate&apos;s language (default: the system&apos;s).</source>
        <translation>--lang en|zh_CN 选择校准证书的语言（默认：系统语言）。</translation>
    </message>
    <message>
        <source>A calibration profile (magbench-cli calibrate --out).</source>
        <translation>校准配置文件（magbench-cli calibrate --out 所写）。</translation>
    </message>
    <message>
        <source>Write the certificate here.</source>
        <translation>将校准证书写到此处。</translation>
    </message>
    <message>
        <source>The recording the profile came from (default: the profile&apos;s own, when that file exists).</source>
        <translation>校准配置文件所依据的记录（默认：校准配置文件中记载的记录，若该文件存在）。</translation>
    </message>
    <message>
        <source>Also write each page as an image (page-1.png, …) into this folder.</source>
        <translation>同时将每页作为图像（page-1.png 等）写入此文件夹。</translation>
    </message>
    <message>
        <source>Resolution of the page images.</source>
        <translation>页面图像的分辨率。</translation>
    </message>
    <message>
        <source>report needs exactly one PROFILE.json</source>
        <translation>report 需要且仅需要一个 PROFILE.json</translation>
    </message>
    <message>
        <source>note: %1 has %2 samples, the profile was made from %3</source>
        <translation>注意：%1 有 %2 个样本，而校准配置文件由 %3 个样本得出</translation>
    </message>
    <message>
        <source>note: the profile names no recording; the certificate says &quot;%1&quot;</source>
        <translation>注意：校准配置文件未记载记录；校准证书上注明“%1”</translation>
    </message>
    <message>
        <source>note: recording %1 not found; the certificate says &quot;%2&quot;</source>
        <translation>注意：未找到记录 %1；校准证书上注明“%2”</translation>
    </message>
    <message>
        <source>Certificate written to %1 (%2 pages)</source>
        <translation>校准证书已写入 %1（%2 页）</translation>
    </message>
    <message>
        <source>Certificate written to %1 (%2 pages, without plots)</source>
        <translation>校准证书已写入 %1（%2 页，无图）</translation>
    </message>
    <message>
        <source>--png-dir %1: cannot be created</source>
        <translation>--png-dir %1：无法创建</translation>
    </message>
    <message>
        <source>%1: cannot be written</source>
        <translation>%1：无法写入</translation>
    </message>
    <message>
        <source>Page %1 written to %2</source>
        <translation>第 %1 页已写入 %2</translation>
    </message>
    <message>
        <source>Print the certificate&apos;s text, page by page, one drawn text a line: what a script reads the figures from.</source>
        <translation>逐页打印证书的文字，每行一段绘制的文字：供脚本读取数值。</translation>
    </message>
    <message>
        <source>report needs --pdf FILE.pdf (or --png-dir DIR, or --text)</source>
        <translation>report 需要 --pdf FILE.pdf（或 --png-dir DIR，或 --text）</translation>
    </message>
    <message>
        <source>--- page %1 ---</source>
        <translation>--- 第 %1 页 ---</translation>
    </message>
    <message>
        <source>How the residual is judged against its limit: simple (PASS when within it) or guarded (PASS only when the residual plus its expanded uncertainty U is within it, ILAC-G8). The certificate states the rule and the uncertainty budget.</source>
        <translation>残差相对其限值的判定方式：simple（在限值内即为通过）或 guarded（仅当残差加上其扩展不确定度 U 仍在限值内时才通过，ILAC-G8）。校准证书会注明所用的判定规则和不确定度预算。</translation>
    </message>
    <message>
        <source>RULE</source>
        <translation>规则</translation>
    </message>
    <message>
        <source>--decision-rule &quot;%1&quot;: use simple or guarded</source>
        <translation>--decision-rule &quot;%1&quot;：请使用 simple 或 guarded</translation>
    </message>
</context>
<context>
    <name>cli::serve-sim</name>
    <message>
        <source>The simulated magnetometer: opens a pseudo-terminal, prints its path on the first line, and streams samples as the device&apos;s firmware would until stopped (Ctrl-C).</source>
        <translation>模拟磁强计：打开一个伪终端，在第一行打印其路径，并像设备固件那样持续发送样本，直到被停止（Ctrl-C）。</translation>
    </message>
    <message>
        <source>Samples per second.</source>
        <translation>每秒样本数。</translation>
    </message>
    <message>
        <source>tumble (a hand), sphere, sweep, shake or yaw.</source>
        <translation>tumble（手持）、sphere、sweep、shake 或 yaw。</translation>
    </message>
    <message>
        <source>Sensor errors: paper, random, or a JSON file.</source>
        <translation>传感器误差：paper、random，或一个 JSON 文件。</translation>
    </message>
    <message>
        <source>Gaussian noise per axis (nT).</source>
        <translation>每轴的高斯噪声（nT）。</translation>
    </message>
    <message>
        <source>Seed of the motion, errors and noise.</source>
        <translation>运动、误差和噪声的种子。</translation>
    </message>
    <message>
        <source>Field magnitude (nT).</source>
        <translation>磁场强度（nT）。</translation>
    </message>
    <message>
        <source>Field inclination (degrees).</source>
        <translation>地磁倾角（度）。</translation>
    </message>
    <message>
        <source>Stream this recording (x,y,z in nT) instead of simulating.</source>
        <translation>发送此记录（x,y,z，单位 nT），而不是模拟。</translation>
    </message>
    <message>
        <source>Stop after this long (default: until stopped).</source>
        <translation>运行此时长后停止（默认：直到被停止）。</translation>
    </message>
    <message>
        <source>Stop after this many samples.</source>
        <translation>发送此数量的样本后停止。</translation>
    </message>
    <message>
        <source>Fault: a burst of random bytes after every N-th sample.</source>
        <translation>故障：每第 N 个样本之后插入一串随机字节。</translation>
    </message>
    <message>
        <source>Fault: the first N calibration packets are lost (no echo).</source>
        <translation>故障：前 N 个校准数据包丢失（无回显）。</translation>
    </message>
    <message>
        <source>The device&apos;s UART rate: a client at another rate reads garbage.</source>
        <translation>设备的 UART 波特率：以其他波特率读取的客户端只会读到乱码。</translation>
    </message>
    <message>
        <source>--trajectory &quot;%1&quot;: use tumble, sphere, sweep, shake or yaw</source>
        <translation>--trajectory &quot;%1&quot;：请使用 tumble、sphere、sweep、shake 或 yaw</translation>
    </message>
    <message>
        <source>simulated %1 magnetometer on %2 at %3 samples/s; Ctrl-C stops it</source>
        <translation>模拟 %1 磁强计位于 %2，每秒 %3 个样本；按 Ctrl-C 停止</translation>
    </message>
    <message>
        <source>How the MotionCal firmware takes a calibration and echoes it: immediate (at once, nothing periodic), nxp (NXPMotionSense: one byte per loop pass, Cal1:/Cal2: in a cycle of about 100 passes, restarted by a write), adafruit (the Adafruit calibration sketch: the same, not restarted) or silent (stores, never echoes).</source>
        <translation>MotionCal 固件如何接收并回显校准：immediate（立即，无周期性回显）、nxp（NXPMotionSense：每次循环读取一个字节，Cal1:/Cal2: 以约 100 次循环为周期，写入后重新开始）、adafruit（Adafruit 校准程序：相同，但不重新开始）或 silent（保存，从不回显）。</translation>
    </message>
    <message>
        <source>The firmware&apos;s loop pass with --echo nxp|adafruit|silent.</source>
        <translation>使用 --echo nxp|adafruit|silent 时固件每次循环的时长。</translation>
    </message>
    <message>
        <source>Where in its echo cycle the firmware starts (pass 0–100).</source>
        <translation>固件从其回显周期的哪一处开始（第 0–100 次循环）。</translation>
    </message>
    <message>
        <source>--echo &quot;%1&quot;: use immediate, nxp, adafruit or silent</source>
        <translation>--echo &quot;%1&quot;：请使用 immediate、nxp、adafruit 或 silent</translation>
    </message>
    <message>
        <source>sent %1 samples; calibration packets stored: %2</source>
        <translation>已发送 %1 个样本；已保存的校准数据包：%2</translation>
    </message>
    <message>
        <source>A firmware that echoes what it likes, for testing write-back: none, reboot (echoes the new Cal1:, then its old values: never stored), stale (new Cal1:, an old Cal1:, new Cal2:), split (stores only the Cal1 half of odd packets, only the Cal2 half of even ones), late (echoes --echo-delay-ms after storing) or partial (Cal1: only).</source>
        <translation>随意回显的固件，用于测试写回：none、reboot（回显新的 Cal1:，然后是旧值：从未存储）、stale（新 Cal1:、旧 Cal1:、新 Cal2:）、split（奇数包只存 Cal1 半部，偶数包只存 Cal2 半部）、late（存储后 --echo-delay-ms 才回显）或 partial（只有 Cal1:）。</translation>
    </message>
    <message>
        <source>How late the echo comes with --fault late.</source>
        <translation>使用 --fault late 时回显延迟多久。</translation>
    </message>
    <message>
        <source>The device holds non-zero accelerometer and gyro offsets from an earlier calibration.</source>
        <translation>设备保存着先前校准留下的非零加速度计和陀螺仪零偏。</translation>
    </message>
    <message>
        <source>--fault &quot;%1&quot;: use none, reboot, stale, split, late or partial</source>
        <translation>--fault “%1”：请用 none、reboot、stale、split、late 或 partial</translation>
    </message>
    <message>
        <source>stored calibration packet %1: hard iron (%2, %3, %4) µT, field %5 µT; it holds soft-iron diagonal (%6, %7, %8), accelerometer offsets (%9, %10, %11), gyro offsets (%12, %13, %14)</source>
        <translation>已存储第 %1 个校准数据包：硬磁 (%2, %3, %4) µT，磁场 %5 µT；设备现保存软磁对角线 (%6, %7, %8)、加速度计零偏 (%9, %10, %11)、陀螺仪零偏 (%12, %13, %14)</translation>
    </message>
    <message>
        <source>How much faster than a hand the simulated operator turns.</source>
        <translation>模拟操作员比手动转动快多少倍。</translation>
    </message>
    <message>
        <source>motioncal, uni, hmr2300-ascii, hmr2300-binary, csv, mavlink (a bare SCALED_IMU stream), mavlink-ardupilot or mavlink-px4 (a simulated flight controller: parameters, two compasses, each corrected by the parameters it holds).</source>
        <translation>motioncal、uni、hmr2300-ascii、hmr2300-binary、csv、mavlink（单纯的 SCALED_IMU 数据流）、mavlink-ardupilot 或 mavlink-px4（模拟飞控：带参数和两个罗盘，每个罗盘都按飞控保存的参数校正）。</translation>
    </message>
    <message>
        <source>A flight controller (--protocol mavlink-ardupilot|mavlink-px4) that misbehaves: none, round (stores and answers values rounded to 3 decimals), refuse (answers PARAM_SET with the old value and keeps it), silent (stores, never answers PARAM_SET) or flood (also sends ATTITUDE and GPS_RAW_INT at 50 Hz each).</source>
        <translation>行为异常的飞控（--protocol mavlink-ardupilot|mavlink-px4）：none、round（保存并应答舍入到 3 位小数的值）、refuse（以旧值应答 PARAM_SET 并保留旧值）、silent（保存，但从不应答 PARAM_SET）或 flood（另外以各 50 Hz 发送 ATTITUDE 和 GPS_RAW_INT）。</translation>
    </message>
    <message>
        <source>What the flight controller holds at start: factory (no calibration) or stale (an earlier calibration&apos;s offsets and matrix).</source>
        <translation>飞控启动时保存的内容：factory（无校准）或 stale（先前校准的零偏和矩阵）。</translation>
    </message>
    <message>
        <source>--protocol &quot;%1&quot;: use motioncal, uni, hmr2300-ascii, hmr2300-binary, csv, mavlink, mavlink-ardupilot or mavlink-px4</source>
        <translation>--protocol &quot;%1&quot;：请使用 motioncal、uni、hmr2300-ascii、hmr2300-binary、csv、mavlink、mavlink-ardupilot 或 mavlink-px4</translation>
    </message>
    <message>
        <source>--vehicle-fault &quot;%1&quot;: use none, round, refuse, silent or flood</source>
        <translation>--vehicle-fault &quot;%1&quot;：请使用 none、round、refuse、silent 或 flood</translation>
    </message>
    <message>
        <source>--vehicle-start &quot;%1&quot;: use factory or stale</source>
        <translation>--vehicle-start &quot;%1&quot;：请使用 factory 或 stale</translation>
    </message>
    <message>
        <source>the flight controller stored %1 = %2</source>
        <translation>飞控已保存 %1 = %2</translation>
    </message>
    <message>
        <source>simulated %1 flight controller (MAVLink 2, system 1, component 1) on %2, SCALED_IMU and SCALED_IMU2 at %3 messages/s; Ctrl-C stops it</source>
        <translation>模拟 %1 飞控（MAVLink 2，系统 1，组件 1）位于 %2，以每秒 %3 条消息发送 SCALED_IMU 和 SCALED_IMU2；按 Ctrl-C 停止</translation>
    </message>
    <message>
        <source>sent %1 samples; parameters stored: %2</source>
        <translation>已发送 %1 个样本；已保存的参数：%2</translation>
    </message>
</context>
<context>
    <name>cli::shake</name>
    <message>
        <source>no shake error: no pairs of samples a %1° turn apart</source>
        <translation>无晃动误差：没有相隔 %1° 转动的样本对</translation>
    </message>
    <message>
        <source>shake error per %1° of turn: raw %2</source>
        <translation>每 %1° 转动的晃动误差：原始 %2</translation>
    </message>
    <message>
        <source>shake error per %1° of turn: raw %2, corrected %3</source>
        <translation>每 %1° 转动的晃动误差：原始 %2，校正后 %3</translation>
    </message>
    <message>
        <source>shake error per %1° of turn: raw %2, corrected %3 (%4× smaller)</source>
        <translation>每 %1° 转动的晃动误差：原始 %2，校正后 %3（减小为 1/%4）</translation>
    </message>
    <message>
        <source>typical (median): raw %1, corrected %2</source>
        <translation>典型值（中位数）：原始 %1，校正后 %2</translation>
    </message>
    <message>
        <source>typical (median): raw %1</source>
        <translation>典型值（中位数）：原始 %1</translation>
    </message>
    <message>
        <source>%1 pairs of samples turned %2–%3° apart; |B| modelled to degree %4</source>
        <translation>%1 对样本，相隔转动 %2–%3°；|B| 模型阶数 %4</translation>
    </message>
    <message>
        <source>corrected on the samples the calibration was fitted to: optimistic; `magbench-cli shake OTHER.csv --profile P` on another recording gives an independent figure</source>
        <translation>校正后的值是在拟合校准所用的同一批样本上计算的：偏乐观；对另一份记录运行 `magbench-cli shake OTHER.csv --profile P` 可得到独立的数值</translation>
    </message>
    <message>
        <source>The paper&apos;s shake error of a recording: how much the total field changes when the sensor turns by a step, because of the sensor&apos;s own errors (raw, and corrected with a profile).</source>
        <translation>记录的晃动误差（论文定义）：传感器转动一个步长时，由于其自身误差，总场变化了多少（原始值，以及用校准配置文件校正后的值）。</translation>
    </message>
    <message>
        <source>The raw recording (x,y,z in the device&apos;s units).</source>
        <translation>原始记录（x,y,z，设备自身的单位）。</translation>
    </message>
    <message>
        <source>Also the shake error after this calibration.</source>
        <translation>同时给出经此校准后的晃动误差。</translation>
    </message>
    <message>
        <source>The attitude change (degrees, 0.1–30).</source>
        <translation>姿态变化（度，0.1–30）。</translation>
    </message>
    <message>
        <source>The unit to print fields in: nT, uT (µT) or mG.</source>
        <translation>输出磁场所用的单位：nT、uT（µT）或 mG。</translation>
    </message>
    <message>
        <source>The recording&apos;s raw units (nT, uT, gauss, counts:NT, auto); default the profile&apos;s, else auto.</source>
        <translation>记录的原始单位（nT、uT、gauss、counts:NT、auto）；默认取校准配置文件中的单位，否则为 auto。</translation>
    </message>
    <message>
        <source>UNITS</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Print one JSON object (always nT).</source>
        <translation>输出一个 JSON 对象（始终为 nT）。</translation>
    </message>
    <message>
        <source>shake needs one FILE.csv</source>
        <translation>shake 需要一个 FILE.csv</translation>
    </message>
    <message>
        <source>--units &quot;%1&quot;: use %2</source>
        <translation>--units &quot;%1&quot;：请使用 %2</translation>
    </message>
    <message>
        <source>--input-units: %1</source>
        <translation>--input-units：%1</translation>
    </message>
    <message>
        <source>shake error per %1° of turn: raw %2%3 — only %4 pairs (fewer than %5): too few for a figure, no ratio</source>
        <translation>每转动 %1° 的晃动误差：原始 %2%3 — 只有 %4 对（少于 %5）：太少，不足以给出数值，不给比值</translation>
    </message>
    <message>
        <source>, corrected %1</source>
        <translation>，校正后 %1</translation>
    </message>
</context>
<context>
    <name>cli::simulate</name>
    <message>
        <source>Writes a simulated recording: header t,x,y,z,ref_x,ref_y,ref_z, the raw output and the true field in nT.</source>
        <translation>写出一份模拟记录：表头 t,x,y,z,ref_x,ref_y,ref_z，即原始输出和真实磁场，单位 nT。</translation>
    </message>
    <message>
        <source>sweep, shake, sphere, yaw, tumble (a hand turning it) or partial (a hand that reaches only --coverage of the sphere).</source>
        <translation>sweep、shake、sphere、yaw、tumble（手持转动）或 partial（手只转到球面的 --coverage 比例）。</translation>
    </message>
    <message>
        <source>NAME</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Orientations for shake, sphere, yaw, tumble and partial.</source>
        <translation>shake、sphere、yaw、tumble 和 partial 的姿态数。</translation>
    </message>
    <message>
        <source>The share of the sphere a partial trajectory reaches (0–1).</source>
        <translation>partial 轨迹所达到的球面比例（0–1）。</translation>
    </message>
    <message>
        <source>SHARE</source>
        <translation>比例</translation>
    </message>
    <message>
        <source>A slow disturbance of the field: AR(1) per axis with this standard deviation (nT).</source>
        <translation>磁场的缓慢扰动：每轴一个 AR(1) 过程，标准差为此值（nT）。</translation>
    </message>
    <message>
        <source>Its correlation time (s).</source>
        <translation>扰动的相关时间（s）。</translation>
    </message>
    <message>
        <source>The field&apos;s magnitude drifts by this much per second (nT/s).</source>
        <translation>磁场强度每秒漂移此值（nT/s）。</translation>
    </message>
    <message>
        <source>Sweep step in degrees (the sweep runs from 1° to 361°).</source>
        <translation>扫描步长，单位度（扫描从 1° 到 361°）。</translation>
    </message>
    <message>
        <source>Gaussian noise per axis (nT, standard deviation).</source>
        <translation>每轴的高斯噪声（nT，标准差）。</translation>
    </message>
    <message>
        <source>Quantisation step of the output (nT); 0 for none.</source>
        <translation>输出的量化步长（nT）；0 表示不量化。</translation>
    </message>
    <message>
        <source>Seed of the random orientations and noise.</source>
        <translation>随机姿态和噪声的种子。</translation>
    </message>
    <message>
        <source>paper, random, or a JSON file with alpha … qz_nT.</source>
        <translation>paper、random，或含 alpha … qz_nT 的 JSON 文件。</translation>
    </message>
    <message>
        <source>Field magnitude (nT).</source>
        <translation>磁场强度（nT）。</translation>
    </message>
    <message>
        <source>Field inclination (degrees).</source>
        <translation>地磁倾角（度）。</translation>
    </message>
    <message>
        <source>Field declination (degrees).</source>
        <translation>地磁偏角（度）。</translation>
    </message>
    <message>
        <source>Sample rate for the time column (Hz).</source>
        <translation>时间列的采样率（Hz）。</translation>
    </message>
    <message>
        <source>Use the exact-angle projection (paper eq. 1).</source>
        <translation>使用精确角度投影（论文式 1）。</translation>
    </message>
    <message>
        <source>The CSV file to write.</source>
        <translation>要写出的 CSV 文件。</translation>
    </message>
    <message>
        <source>simulate needs --out FILE.csv</source>
        <translation>simulate 需要 --out FILE.csv</translation>
    </message>
    <message>
        <source>--trajectory &quot;%1&quot;: use sweep, shake, sphere, yaw, tumble or partial</source>
        <translation>--trajectory &quot;%1&quot;：请使用 sweep、shake、sphere、yaw、tumble 或 partial</translation>
    </message>
    <message>
        <source>wrote %1 samples to %2</source>
        <translation>已将 %1 个样本写入 %2</translation>
    </message>
</context>
<context>
    <name>cli::support</name>
    <message>
        <source>--%1 &quot;%2&quot; is not a number</source>
        <translation>--%1 &quot;%2&quot; 不是数字</translation>
    </message>
    <message>
        <source>--%1 %2 is out of range (%3 to %4)</source>
        <translation>--%1 %2 超出范围（%3 至 %4）</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number</source>
        <translation>&quot;%1&quot; 不是数字</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not two numbers A,B</source>
        <translation>&quot;%1&quot; 不是两个数 A,B</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not three numbers X,Y,Z</source>
        <translation>&quot;%1&quot; 不是三个数 X,Y,Z</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not %2 numbers</source>
        <translation>&quot;%1&quot; 不是 %2 个数</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: %2 is out of range (at most %3 in size)</source>
        <translation>&quot;%1&quot;：%2 超出范围（绝对值至多 %3）</translation>
    </message>
    <message>
        <source>--params %1: cannot be read (%2); give &quot;paper&quot; or a JSON file</source>
        <translation>--params %1：无法读取（%2）；请给出 &quot;paper&quot; 或一个 JSON 文件</translation>
    </message>
    <message>
        <source>--params %1: not a JSON object (%2)</source>
        <translation>--params %1：不是 JSON 对象（%2）</translation>
    </message>
    <message>
        <source>param</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>given</source>
        <translation>给定</translation>
    </message>
    <message>
        <source>estimate ± σ</source>
        <translation>估计值 ± σ</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>论文值</translation>
    </message>
    <message>
        <source>%1  (held)</source>
        <translation>%1（固定）</translation>
    </message>
    <message>
        <source>undetermined</source>
        <translation>无法确定</translation>
    </message>
    <message>
        <source>poorly determined</source>
        <translation>确定性差</translation>
    </message>
    <message>
        <source>residual rms %1 nT over %2 samples, %3 iterations</source>
        <translation>残差均方根 %1 nT，共 %2 个样本，迭代 %3 次</translation>
    </message>
    <message>
        <source>model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>params</source>
        <translation>参数数</translation>
    </message>
    <message>
        <source>rms nT</source>
        <translation>均方根 nT</translation>
    </message>
    <message>
        <source>held-out nT</source>
        <translation>留出 nT</translation>
    </message>
    <message>
        <source>BIC</source>
        <translation>BIC</translation>
    </message>
    <message>
        <source>determined</source>
        <translation>可确定</translation>
    </message>
    <message>
        <source>plausible</source>
        <translation>合理</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>barely</source>
        <translation>勉强</translation>
    </message>
    <message>
        <source>NO</source>
        <translation>否</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>否：%1</translation>
    </message>
    <message>
        <source>recommended: %1</source>
        <translation>推荐：%1</translation>
    </message>
    <message>
        <source>Calibration of %1: %2 samples in %3 (%4 nT each)</source>
        <translation>%1 的校准：%2 个样本，单位 %3（每单位 %4 nT）</translation>
    </message>
    <message>
        <source>Reference field: %1 nT (%2)</source>
        <translation>参考磁场：%1 nT（%2）</translation>
    </message>
    <message>
        <source>Reference field: unknown, so the absolute scale is unknown: the correction keeps the ellipsoid&apos;s volume and maps onto %1 nT. Give --field NT or --field wmm:LAT,LON,ALT_M,DATE for an absolute scale.</source>
        <translation>参考磁场：未知，因此绝对标度未知：校正保持椭球的体积，并映射到 %1 nT。要得到绝对标度，请给出 --field NT 或 --field wmm:LAT,LON,ALT_M,DATE。</translation>
    </message>
    <message>
        <source>Parameters of %1 ± σ</source>
        <translation>%1 的参数 ± σ</translation>
    </message>
    <message>
        <source>residual rms %1 nT (%2 % of the field) over %3 samples</source>
        <translation>残差均方根 %1 nT（磁场的 %2 %），共 %3 个样本</translation>
    </message>
    <message>
        <source>robust loss: δ = %1 nT, %2 % of the samples down-weighted</source>
        <translation>稳健损失：δ = %1 nT，%2 % 的样本被降权</translation>
    </message>
    <message>
        <source>Correlations</source>
        <translation>相关系数</translation>
    </message>
    <message>
        <source>Correction B = A·(raw_nT − b)</source>
        <translation>校正 B = A·(raw_nT − b)</translation>
    </message>
    <message>
        <source>Quality gates</source>
        <translation>质量门限</translation>
    </message>
    <message>
        <source>[pass]</source>
        <translation>[通过]</translation>
    </message>
    <message>
        <source>[FAIL]</source>
        <translation>[未通过]</translation>
    </message>
    <message>
        <source>Verdict: PASS: every gate passes</source>
        <translation>结论：通过：所有质量门限均通过</translation>
    </message>
    <message>
        <source>Verdict: FAIL: %1</source>
        <translation>结论：未通过：%1</translation>
    </message>
    <message>
        <source>, </source>
        <comment>between the failing gates</comment>
        <translation>、</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <comment>a fit that could not run</comment>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source>Model ladder (same samples; held out: each of the orientation regions predicted by the fit without it, each region alike)</source>
        <translation>模型阶梯（同一组样本；留出：每个姿态区域由不含该区域的拟合来预测，各区域同权）</translation>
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
    <message>
        <source>Replace an existing calibration profile at the output.</source>
        <translation>覆盖输出处已有的校准配置文件。</translation>
    </message>
</context>
<context>
    <name>cli::vehicle</name>
    <message>
        <source>MAVLink: the vehicle&apos;s compass, 1…3 (SCALED_IMU, SCALED_IMU2, SCALED_IMU3); default 1, or the profile&apos;s.</source>
        <translation>MAVLink：飞行器的罗盘，1…3（SCALED_IMU、SCALED_IMU2、SCALED_IMU3）；默认 1，或校准配置文件中记录的罗盘。</translation>
    </message>
    <message>
        <source>MAVLink: MagBench&apos;s own system id as a ground station (default 255).</source>
        <translation>MAVLink：MagBench 作为地面站使用的系统 ID（默认 255）。</translation>
    </message>
    <message>
        <source>MAVLink: the IMU message rate to ask the vehicle for (default 50).</source>
        <translation>MAVLink：向飞行器请求的 IMU 消息频率（默认 50）。</translation>
    </message>
    <message>
        <source>--compass must be 1, 2 or 3</source>
        <translation>--compass 须为 1、2 或 3</translation>
    </message>
    <message>
        <source>compass %1 (device id %2, %3 frames)</source>
        <translation>罗盘 %1（设备 ID %2，%3 帧）</translation>
    </message>
    <message>
        <source>compass %1 (%2 frames)</source>
        <translation>罗盘 %1（%2 帧）</translation>
    </message>
    <message>
        <source>none heard yet</source>
        <translation>尚未收到任何罗盘</translation>
    </message>
    <message>
        <source>the vehicle&apos;s compasses: %1</source>
        <translation>飞行器的罗盘：%1</translation>
    </message>
    <message>
        <source>the vehicle says: %1</source>
        <translation>飞行器报告：%1</translation>
    </message>
    <message>
        <source>No ArduPilot or PX4 vehicle answered on %1 within %2 s (%3). Nothing was sent.</source>
        <translation>%2 秒内 %1 上没有 ArduPilot 或 PX4 飞行器应答（%3）。未发送任何内容。</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>注意：%1</translation>
    </message>
    <message>
        <source>writing %1 parameters into %2</source>
        <translation>正在将 %1 个参数写入 %2</translation>
    </message>
    <message>
        <source>the vehicle&apos;s own |B| for %1 s before (turn it meanwhile)…</source>
        <translation>写入前先测量飞行器自身的 |B| %1 秒（期间请转动它）…</translation>
    </message>
    <message>
        <source>the write did not end</source>
        <translation>写入未能结束</translation>
    </message>
    <message>
        <source>(not read)</source>
        <translation>（未读取）</translation>
    </message>
    <message>
        <source>read back %1</source>
        <translation>回读 %1</translation>
    </message>
    <message>
        <source>no read-back</source>
        <translation>无回读</translation>
    </message>
    <message>
        <source>confirmed</source>
        <translation>已确认</translation>
    </message>
    <message>
        <source>put back</source>
        <translation>已恢复</translation>
    </message>
    <message>
        <source>NOT confirmed</source>
        <translation>未确认</translation>
    </message>
    <message>
        <source>the vehicle&apos;s own |B| before: %1</source>
        <translation>写入前飞行器自身的 |B|：%1</translation>
    </message>
    <message>
        <source>the vehicle&apos;s own |B| after:  %1</source>
        <translation>写入后飞行器自身的 |B|：%1</translation>
    </message>
</context>
<context>
    <name>cli::write</name>
    <message>
        <source>The calibration profile.</source>
        <translation>校准配置文件。</translation>
    </message>
    <message>
        <source>The device&apos;s port: /dev/ttyACM0, a pty, …</source>
        <translation>设备的串口：/dev/ttyACM0、pty 等</translation>
    </message>
    <message>
        <source>PATH</source>
        <translation>路径</translation>
    </message>
    <message>
        <source>Baud rate.</source>
        <translation>波特率。</translation>
    </message>
    <message>
        <source>How often to send before giving up.</source>
        <translation>放弃前发送的次数。</translation>
    </message>
    <message>
        <source>Write a calibration whose quality gates failed.</source>
        <translation>写入未通过质量门限的校准。</translation>
    </message>
    <message>
        <source>write needs PROFILE.json and --port PATH</source>
        <translation>write 需要 PROFILE.json 和 --port PATH</translation>
    </message>
    <message>
        <source>%1 (sensor %2) did not pass: %3. Nothing was sent; give --force to write it anyway.</source>
        <translation>%1（传感器 %2）未通过：%3。未发送任何内容；如仍要写入，请给出 --force。</translation>
    </message>
    <message>
        <source>not named</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>writing a calibration that did not pass (--force): %1</source>
        <translation>正在写入未通过的校准（--force）：%1</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>注意：%1</translation>
    </message>
    <message>
        <source>How long to wait for a matching echo after each send. The default covers the slowest known firmware: the Adafruit calibration sketch reads one byte per loop pass and echoes in a cycle of its own, so a whole new echo can take 167 passes: 3.4 s at a 20 ms pass, 5 s at 30 ms.</source>
        <translation>每次发送后等待一致回显的时长。默认值涵盖已知最慢的固件：Adafruit 校准程序每次循环读取一个字节，并按自己的周期回显，完整的新回显可能需要 167 次循环：循环为 20 ms 时需 3.4 秒，30 ms 时需 5 秒。</translation>
    </message>
    <message>
        <source>How long to listen for what the device holds before sending (0: send at once, without asking).</source>
        <translation>发送前监听设备当前保存校准的时长（0：立即发送，不先读取）。</translation>
    </message>
    <message>
        <source>Writes a profile into a device running NXPMotionSense or Adafruit Sensor_Calibration firmware: the 68-byte MotionCal packet, confirmed by the firmware&apos;s Cal1:/Cal2: echo. It reads what the device echoes first: a device that holds this calibration already is not written again, and what it held otherwise is said; the accelerometer and gyro offsets it echoed are sent back unchanged (zero when it echoed none, and said so). The packet is sent once and sent again only when no matching echo came within --timeout-ms. Confirmed means the latest Cal1: and the latest Cal2: both repeat what was sent, and no line within --settle-ms after says otherwise. Exit 0 confirmed (or already held), 1 bad profile or a port that does not open, 2 usage, 4 sent (or perhaps sent) but not confirmed, also when the port is lost after sending, 5 refused: the calibration failed its quality gates (--force writes it anyway).</source>
        <translation>把校准配置文件写入运行 NXPMotionSense 或 Adafruit Sensor_Calibration 固件的设备：68 字节的 MotionCal 数据包，由固件的 Cal1:/Cal2: 回显确认。它先读取设备的回显：已保存此校准的设备不会再次写入，否则会说明它原来保存的内容；它回显的加速度计和陀螺仪零偏原样发回（没有回显时为零，并会说明）。数据包只发送一次，仅当 --timeout-ms 内没有匹配的回显时才再次发送。“已确认”指最新的 Cal1: 和最新的 Cal2: 都复述了所发送的内容，且之后 --settle-ms 内没有任何一行与之矛盾。退出码 0 已确认（或已保存），1 校准配置文件有误或端口打不开，2 用法错误，4 已发送（或可能已发送）但未确认，发送后端口丢失时也是 4，5 拒绝：该校准未通过质量门限（--force 仍写入）。</translation>
    </message>
    <message>
        <source>After a matching echo, how long a later line may still take it back (a reboot, a half stored); the next matching Cal1:/Cal2: pair ends it sooner. 0: confirm at once.</source>
        <translation>匹配的回显之后，后来的一行还能推翻它的时长（重启、只存了一半）；下一对匹配的 Cal1:/Cal2: 会提前结束等待。0：立即确认。</translation>
    </message>
    <message>
        <source>motioncal (the 68-byte packet) or mavlink (an ArduPilot or PX4 flight controller&apos;s parameters, each confirmed by read-back). Default: mavlink for a profile recorded from a vehicle&apos;s compass.</source>
        <translation>motioncal（68 字节的数据包）或 mavlink（ArduPilot 或 PX4 飞控的参数，每个都经回读确认）。默认：从飞行器罗盘记录的校准配置文件使用 mavlink。</translation>
    </message>
    <message>
        <source>MAVLink: how long to watch the vehicle&apos;s own |B| before and after the write (0: not).</source>
        <translation>MAVLink：写入前后各观察飞行器自身 |B| 的时长（0：不观察）。</translation>
    </message>
    <message>
        <source>MAVLink: write a profile that was not recorded from this vehicle&apos;s compass (nothing then says it is its own).</source>
        <translation>MAVLink：写入并非从该飞行器罗盘记录的校准配置文件（此时无从表明它属于该罗盘）。</translation>
    </message>
    <message>
        <source>--protocol must be motioncal or mavlink</source>
        <translation>--protocol 须为 motioncal 或 mavlink</translation>
    </message>
</context>
</TS>
