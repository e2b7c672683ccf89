<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>asfound</name>
    <message>
        <source>residual %1 nT against %2 nT (needs ≤ %3 nT): %4</source>
        <translation>残差 %1 nT，相对 %2 nT（需要 ≤ %3 nT）：%4</translation>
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
        <source>As found (with calibration %1 of %2, %3, %4): %5</source>
        <translation>校准前状态（用 %2 的第 %1 次校准，%3，%4）：%5</translation>
    </message>
    <message>
        <source>As left (with this calibration): %1</source>
        <translation>校准后状态（用本次校准）：%1</translation>
    </message>
    <message>
        <source>%1 nT %2 (calibration %3, %4) → %5 nT %6 (needs ≤ %7 nT)</source>
        <translation>%1 nT %2（第 %3 次校准，%4）→ %5 nT %6（需要 ≤ %7 nT）</translation>
    </message>
</context>
<context>
    <name>budget</name>
    <message>
        <source>sensor noise</source>
        <translation>传感器噪声</translation>
    </message>
    <message>
        <source>measured from adjacent samples (the %1 datasheet: %2 nT)</source>
        <translation>由相邻样本测得（%1 数据手册：%2 nT）</translation>
    </message>
    <message>
        <source>measured from adjacent samples of this calibration</source>
        <translation>由本次校准的相邻样本测得</translation>
    </message>
    <message>
        <source>datasheet noise of the %1</source>
        <translation>%1 数据手册给出的噪声</translation>
    </message>
    <message>
        <source>not known: not measured, and no datasheet noise</source>
        <translation>未知：未测得，数据手册也未给出噪声</translation>
    </message>
    <message>
        <source>reference field</source>
        <translation>参考磁场</translation>
    </message>
    <message>
        <source>WMM2025 error model, 1σ of F (not the bench&apos;s own disturbance)</source>
        <translation>WMM2025 误差模型，F 的 1σ（不含校准台本身的磁场扰动）</translation>
    </message>
    <message>
        <source>does not apply: field fitted from the data (scale not absolute)</source>
        <translation>不适用：磁场由数据拟合得出（标度非绝对）</translation>
    </message>
    <message>
        <source>stated by the operator</source>
        <translation>由操作员给出</translation>
    </message>
    <message>
        <source>not known: the profile&apos;s reference_uncertainty_nT is not a number ≥ 0</source>
        <translation>未知：校准配置文件中的 reference_uncertainty_nT 不是 ≥ 0 的数</translation>
    </message>
    <message>
        <source>the simulator&apos;s own field: exact</source>
        <translation>模拟器自身的磁场：精确值</translation>
    </message>
    <message>
        <source>not stated by the operator: counted as 0</source>
        <translation>操作员未给出：按 0 计</translation>
    </message>
    <message>
        <source>not known: the profile lacks %1</source>
        <translation>未知：校准配置文件缺少 %1</translation>
    </message>
    <message>
        <source>not known: %1 is undetermined</source>
        <translation>未知：%1 无法确定</translation>
    </message>
    <message>
        <source>not known: the parameters do not give the profile&apos;s correction</source>
        <translation>未知：由这些参数得不出校准配置文件中的校正</translation>
    </message>
    <message>
        <source>not known: its σ do not propagate to a number</source>
        <translation>未知：其 σ 传播后得不到有限数值</translation>
    </message>
    <message>
        <source>every parameter held</source>
        <translation>所有参数均固定</translation>
    </message>
    <message>
        <source>parameters&apos; σ and correlations carried into |B|</source>
        <translation>参数的 σ 及其相关系数传播到 |B|</translation>
    </message>
    <message>
        <source>parameters&apos; σ carried into |B| (no correlations: the upper bound)</source>
        <translation>参数的 σ 传播到 |B|（无相关系数：取上限）</translation>
    </message>
    <message>
        <source>fit (parameters&apos; σ)</source>
        <translation>拟合（参数的 σ）</translation>
    </message>
    <message>
        <source>not known: no field</source>
        <translation>未知：没有磁场值</translation>
    </message>
    <message>
        <source>not known: model %1 unknown</source>
        <translation>未知：无法识别模型 %1</translation>
    </message>
    <message>
        <source>does not apply</source>
        <translation>不适用</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>未给出</translation>
    </message>
    <message>
        <source>not known</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>guarded acceptance</source>
        <translation>保护带接受</translation>
    </message>
    <message>
        <source>simple acceptance</source>
        <translation>简单接受</translation>
    </message>
    <message>
        <source>Decision rule: guarded acceptance (ILAC-G8:09/2019 §4.2.2, guard band w = U)</source>
        <translation>判定规则：保护带接受（ILAC-G8:09/2019 §4.2.2，保护带 w = U）</translation>
    </message>
    <message>
        <source>Decision rule: simple acceptance (ILAC-G8:09/2019 §4.2.1, guard band w = 0)</source>
        <translation>判定规则：简单接受（ILAC-G8:09/2019 §4.2.1，保护带 w = 0）</translation>
    </message>
    <message>
        <source>NOT JUDGED</source>
        <comment>the residual</comment>
        <translation>未评定</translation>
    </message>
    <message>
        <source>%1: the profile records no residual gate to judge.</source>
        <translation>%1：校准配置文件未记录可供判定的残差门限。</translation>
    </message>
    <message>
        <source>PASS</source>
        <comment>the residual</comment>
        <translation>通过</translation>
    </message>
    <message>
        <source>FAIL</source>
        <comment>the residual</comment>
        <translation>未通过</translation>
    </message>
    <message>
        <source>%1: residual %2 nT ≤ limit %3 nT: %4. U = %5 nT is stated, not used: at the limit a false PASS is up to 50 % likely.</source>
        <translation>%1：残差 %2 nT ≤ 限值 %3 nT：%4。U = %5 nT 仅作声明，未用于判定：残差恰在限值处时，误判为通过的概率可高达 50 %。</translation>
    </message>
    <message>
        <source>%1: residual %2 nT &gt; limit %3 nT: %4. U = %5 nT is stated, not used.</source>
        <translation>%1：残差 %2 nT &gt; 限值 %3 nT：%4。U = %5 nT 仅作声明，未用于判定。</translation>
    </message>
    <message>
        <source>FAIL (guarded: within U of the limit)</source>
        <translation>未通过（保护带：距限值不足 U）</translation>
    </message>
    <message>
        <source>%1: residual %2 nT + U %3 nT = %4 nT ≤ limit %5 nT: %6.</source>
        <translation>%1：残差 %2 nT + U %3 nT = %4 nT ≤ 限值 %5 nT：%6。</translation>
    </message>
    <message>
        <source>%1: residual %2 nT ≤ limit %5 nT, but residual + U %3 nT = %4 nT is not: %6.</source>
        <translation>%1：残差 %2 nT ≤ 限值 %5 nT，但残差 + U %3 nT = %4 nT 超出限值：%6。</translation>
    </message>
    <message>
        <source>%1: residual %2 nT &gt; limit %5 nT (U %3 nT, residual + U %4 nT): %6.</source>
        <translation>%1：残差 %2 nT &gt; 限值 %5 nT（U 为 %3 nT，残差 + U 为 %4 nT）：%6。</translation>
    </message>
</context>
<context>
    <name>calibration</name>
    <message>
        <source>no model is determined by these data; showing paper9</source>
        <translation>这些数据无法确定任何模型；显示 paper9</translation>
    </message>
    <message>
        <source>%1: the simplest model the data determine, as no model can be checked by orientation (%2)</source>
        <translation>%1：数据能确定的最简单模型，因为无法按姿态检验任何模型（%2）</translation>
    </message>
    <message>
        <source>; affine12 fits the same, as a scalar fit cannot see the rotation between them, so the physical model is kept</source>
        <translation>；affine12 拟合结果相同，因为标量拟合看不出两者之间的旋转，故保留物理模型</translation>
    </message>
    <message>
        <source>; %1 is implausible (%2)</source>
        <translation>；%1 不合理（%2）</translation>
    </message>
    <message>
        <source>; %1 cannot be checked (%2)</source>
        <translation>；%1 无法检验（%2）</translation>
    </message>
    <message>
        <source>; %1 predicts no better (%2 nT)</source>
        <translation>；%1 的预测并不更好（%2 nT）</translation>
    </message>
    <message>
        <source>; %1 leaves %2 nT on the orientations left out</source>
        <translation>；%1 在留出姿态上残留 %2 nT</translation>
    </message>
    <message>
        <source>; %1 fits closer (%2 nT rms) but nothing shows it predicts the orientations not covered</source>
        <translation>；%1 拟合更贴近（均方根 %2 nT），但没有证据表明它能预测未覆盖的姿态</translation>
    </message>
    <message>
        <source>; no model gives a plausible solution from these data</source>
        <translation>；这些数据下没有模型给出合理的解</translation>
    </message>
    <message>
        <source>%1 samples is too few to calibrate (at least 20, and a few hundred over the whole sphere for a good result)</source>
        <translation>%1 个样本太少，无法校准（至少 20 个；要得到好的结果，需要在整个球面上采集几百个）</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>the %1 fit failed: %2</source>
        <translation>%1 拟合失败：%2</translation>
    </message>
    <message>
        <source>%1: in %2 the median magnitude is %3 nT, which no magnetometer on a bench measures (%4 to %5 nT): the units are wrong; give --units</source>
        <translation>%1：按 %2 计，模值中位数为 %3 nT，校准台上的磁强计不会测到这样的值（%4 至 %5 nT）：单位有误，请用 --units 指定</translation>
    </message>
    <message>
        <source>reading %1</source>
        <translation>正在读取 %1</translation>
    </message>
    <message>
        <source>the reference field: %1</source>
        <translation>参考磁场：%1</translation>
    </message>
    <message>
        <source>%1: cancelled</source>
        <translation>%1：已取消</translation>
    </message>
    <message>
        <source>fitting the model ladder</source>
        <translation>正在拟合模型阶梯</translation>
    </message>
    <message>
        <source>choosing the model</source>
        <translation>正在选择模型</translation>
    </message>
    <message>
        <source>orientation-balanced weights</source>
        <translation>按姿态均衡的权重</translation>
    </message>
    <message>
        <source>equal weights</source>
        <translation>等权重</translation>
    </message>
    <message>
        <source>%1 with %2</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>Outside the orientations recorded it is undetermined: %1 of the %2 regions of field directions hold no sample (%3).</source>
        <translation>在已记录的姿态之外无法确定：%2 个磁场方向区域中有 %1 个没有样本（%3）。</translation>
    </message>
    <message>
        <source>It predicts the orientations recorded to %1 nT (each region of them left out in turn); outside them it is undetermined: %2 of the %3 regions of field directions hold no sample (%4).</source>
        <translation>它对已记录姿态的预测为 %1 nT（依次留出其中每个区域）；在这些姿态之外无法确定：%3 个磁场方向区域中有 %2 个没有样本（%4）。</translation>
    </message>
    <message>
        <source>balanced over orientations (each of the %1 equal-area cells of field directions alike)</source>
        <translation>按姿态均衡（%1 个等面积磁场方向单元各自同权）</translation>
    </message>
    <message>
        <source>equal (every reading alike)</source>
        <translation>等权（每个读数同权）</translation>
    </message>
    <message>
        <source>%1: predicts the orientations left out best (%2 nT, each region alike)</source>
        <translation>%1：对留出姿态的预测最好（%2 nT，各区域同权）</translation>
    </message>
    <message>
        <source>; with %1 it predicts %2 nT (better in %3 of %4 regions)</source>
        <translation>；采用%1时预测为 %2 nT（在 %4 个区域中有 %3 个更好）</translation>
    </message>
    <message>
        <source>; %1 failed (%2)</source>
        <translation>；%1 失败（%2）</translation>
    </message>
    <message>
        <source>; %1 fits the orientations recorded closer (%2 nT against %3 nT) but predicts those left out worse (%4 nT)</source>
        <translation>；%1 对已记录姿态拟合更贴近（%2 nT 对 %3 nT），但对留出姿态预测更差（%4 nT）</translation>
    </message>
    <message>
        <source>a gain of %1, outside 1/%2 … %2 of the units</source>
        <translation>增益为 %1，超出单位的 1/%2 … %2</translation>
    </message>
    <message>
        <source>; with %1 it predicts %2 nT, better in %3 of %4 regions but not by more than their standard error</source>
        <translation>；采用%1时预测为 %2 nT，在 %4 个区域中有 %3 个更好，但幅度未超过其标准误差</translation>
    </message>
    <message>
        <source>; %1: %2</source>
        <translation>；%1：%2</translation>
    </message>
</context>
<context>
    <name>collection</name>
    <message>
        <source>Turn about the vertical</source>
        <translation>绕竖直轴旋转</translation>
    </message>
    <message>
        <source>Hold the sensor level and turn it slowly once around, like a compass on a table.</source>
        <translation>保持传感器水平，缓慢地转一整圈，就像桌上的指南针。</translation>
    </message>
    <message>
        <source>Tip nose up and down</source>
        <translation>俯仰</translation>
    </message>
    <message>
        <source>Now tip it slowly nose up, then nose down, at a few headings.</source>
        <translation>现在在几个航向上，缓慢地将它抬头，再低头。</translation>
    </message>
    <message>
        <source>Roll left and right</source>
        <translation>左右横滚</translation>
    </message>
    <message>
        <source>Roll it slowly onto its left side, then onto its right side.</source>
        <translation>缓慢地将它横滚到左侧，再横滚到右侧。</translation>
    </message>
    <message>
        <source>Tumble into the gaps</source>
        <translation>自由翻转补空</translation>
    </message>
    <message>
        <source>Turn it freely into the directions still empty on the map, toward the red ring.</source>
        <translation>自由翻转，朝着红圈，转向图上仍为空的方向。</translation>
    </message>
    <message>
        <source>slow down: %1°/s is too fast for this step (turn slowly, under %2°/s)</source>
        <translation>请放慢：%1°/s 对这一步太快（请缓慢转动，低于 %2°/s）</translation>
    </message>
    <message>
        <source>slow down: %1°/s is too fast for clean samples</source>
        <translation>请放慢：%1°/s 太快，采不到干净的样本</translation>
    </message>
    <message>
        <source>hold it steadier: the field jumps %1 nT between samples</source>
        <translation>请拿稳一些：样本之间磁场跳变 %1 nT</translation>
    </message>
    <message>
        <source>keep turning</source>
        <translation>请继续转动</translation>
    </message>
</context>
<context>
    <name>csv</name>
    <message>
        <source>%1, line %2: longer than %3 MiB without a line end: this is not a recording</source>
        <translation>%1，第 %2 行：超过 %3 MiB 仍无行尾：这不是记录文件</translation>
    </message>
    <message>
        <source>%1, line %2</source>
        <translation>%1，第 %2 行</translation>
    </message>
    <message>
        <source>%1: not text (the byte \x%2 at column %3): this is not a recording</source>
        <translation>%1：不是文本（第 %3 列的字节 \x%2）：这不是记录文件</translation>
    </message>
    <message>
        <source>%1, column %2: %3 is not a usable value</source>
        <translation>%1，第 %2 列：%3 不是可用的数值</translation>
    </message>
    <message>
        <source>%1, column %2: &quot;%3&quot; is not a number</source>
        <translation>%1，第 %2 列：“%3”不是数字</translation>
    </message>
    <message>
        <source>%1: %2 values where %3 columns are expected</source>
        <translation>%1：应有 %3 列，却有 %2 个值</translation>
    </message>
    <message>
        <source>%1: too large to hold in memory (after line %2)</source>
        <translation>%1：太大，内存容纳不下（在第 %2 行之后）</translation>
    </message>
    <message>
        <source>%1: no data rows</source>
        <translation>%1：没有数据行</translation>
    </message>
    <message>
        <source>%1: no data rows (only the header %2)</source>
        <translation>%1：没有数据行（只有表头 %2）</translation>
    </message>
    <message>
        <source>%1, line %2: a NUL byte: this is not a text file (binary data, a disk image?)</source>
        <translation>%1，第 %2 行：NUL 字节：这不是文本文件（二进制数据？磁盘映像？）</translation>
    </message>
    <message>
        <source>%1 is a folder, not a recording</source>
        <translation>%1 是文件夹，不是记录文件</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1：文件不存在</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <source>%1: reading failed after line %2 (%3)</source>
        <translation>%1：在第 %2 行之后读取失败（%3）</translation>
    </message>
</context>
<context>
    <name>detection</name>
    <message>
        <source>no bytes yet</source>
        <translation>尚未收到字节</translation>
    </message>
    <message>
        <source>no known format in %1 bytes</source>
        <translation>%1 字节中没有已知格式</translation>
    </message>
    <message>
        <source>%1 of %2 lines are %3 lines</source>
        <translation>%2 行中有 %1 行是 %3 行</translation>
    </message>
    <message>
        <source>, %1 more are %2 lines</source>
        <translation>，另有 %1 行是 %2 行</translation>
    </message>
    <message>
        <source>, %1 are Cal1:/Cal2: lines</source>
        <translation>，%1 行是 Cal1:/Cal2: 行</translation>
    </message>
    <message>
        <source>%1 of %2 lines are HMR2300 readings</source>
        <translation>%2 行中有 %1 行是 HMR2300 读数</translation>
    </message>
    <message>
        <source>%1 HMR2300 binary frames cover %2% of %3 bytes</source>
        <translation>%1 个 HMR2300 二进制帧占 %3 字节的 %2%</translation>
    </message>
    <message>
        <source>%1 of %2 lines hold three numbers</source>
        <translation>%2 行中有 %1 行含三个数字</translation>
    </message>
    <message>
        <source>%1 MAVLink frames pass their CRC (%2: %3)</source>
        <translation>%1 个 MAVLink 帧通过了 CRC 校验（%2：%3）</translation>
    </message>
</context>
<context>
    <name>device</name>
    <message>
        <source>a calibration packet has 68 bytes, not %1</source>
        <translation>校准数据包应为 68 字节，而不是 %1</translation>
    </message>
    <message>
        <source>no calibration packet signature (0x75 0x54)</source>
        <translation>没有校准数据包标识（0x75 0x54）</translation>
    </message>
    <message>
        <source>calibration packet CRC mismatch</source>
        <translation>校准数据包 CRC 不符</translation>
    </message>
    <message>
        <source>the echo has %1 and %2 numbers, not 10 and 9</source>
        <translation>回显有 %1 个和 %2 个数字，而不是 10 个和 9 个</translation>
    </message>
    <message>
        <source>%1 number %2 is %3, %4 was sent</source>
        <translation>%1 第 %2 个数字为 %3，发送的是 %4</translation>
    </message>
    <message>
        <source>%1 has %2 numbers, not %3</source>
        <translation>%1 有 %2 个数字，而不是 %3 个</translation>
    </message>
    <message>
        <source>hard iron (%1, %2, %3) µT, field %4 µT, soft-iron diagonal (%5, %6, %7)</source>
        <translation>硬磁 (%1, %2, %3) µT，磁场 %4 µT，软磁对角线 (%5, %6, %7)</translation>
    </message>
</context>
<context>
    <name>export</name>
    <message>
        <source>the profile cannot be exported: %1</source>
        <translation>无法导出该校准配置文件：%1</translation>
    </message>
    <message>
        <source>The profile&apos;s matrix is symmetric, so the firmware&apos;s corrected field is in the profile&apos;s own frame.</source>
        <translation>校准配置文件的矩阵是对称的，因此固件校正后的磁场就在配置文件自身的坐标系中。</translation>
    </message>
    <message>
        <source>a rotation and reflection (the profile&apos;s matrix has a negative determinant)</source>
        <translation>一次旋转加反射（配置文件的矩阵行列式为负）</translation>
    </message>
    <message>
        <source>The firmware holds only a symmetric matrix, so MagBench wrote the symmetric equivalent S = sqrt(AᵀA) of the profile&apos;s %1 matrix A = R·S: |B| is unchanged, but the output frame is the symmetric one, turned by %2 from the profile&apos;s frame (B_firmware = Rᵀ·B_profile).</source>
        <translation>固件只能保存对称矩阵，因此 MagBench 写入了配置文件 %1 矩阵 A = R·S 的对称等效矩阵 S = sqrt(AᵀA)：|B| 不变，但输出坐标系是对称坐标系，相对配置文件的坐标系转过 %2（B_firmware = Rᵀ·B_profile）。</translation>
    </message>
    <message>
        <source>non-symmetric</source>
        <translation>非对称</translation>
    </message>
    <message>
        <source>The profile has no reference field; 50 µT was written.</source>
        <translation>校准配置文件没有参考磁场；已写入 50 µT。</translation>
    </message>
    <message>
        <source>MotionCal packet: hard iron V in µT (subtracted), invW unitless, field B = %1 µT; the firmware&apos;s raw input is µT (NXPMotionSense: counts × 0.1).</source>
        <translation>MotionCal 数据包：硬磁 V 以 µT 为单位（减去），invW 无单位，磁场 B = %1 µT；固件的原始输入以 µT 为单位（NXPMotionSense：计数 × 0.1）。</translation>
    </message>
    <message>
        <source>The common scale %1 is outside %2…%3, where every ArduPilot version applies COMPASS_SCALE, so it is folded into the matrix and COMPASS_SCALE is 0 (no scaling).</source>
        <translation>公共比例 %1 超出 %2…%3（所有 ArduPilot 版本都会应用 COMPASS_SCALE 的范围），因此已并入矩阵，COMPASS_SCALE 为 0（不缩放）。</translation>
    </message>
    <message>
        <source>COMPASS_OFS%1_%2 = %3 mGauss is beyond COMPASS_OFFS_MAX (default 1800): the pre-arm check refuses it unless COMPASS_OFFS_MAX is raised.</source>
        <translation>COMPASS_OFS%1_%2 = %3 mGauss 超过 COMPASS_OFFS_MAX（默认 1800）：除非调高 COMPASS_OFFS_MAX，否则解锁前检查会拒绝它。</translation>
    </message>
    <message>
        <source>COMPASS_DIA%1/ODI%1 are outside what ArduPilot&apos;s own calibrator accepts (0.2 &lt; DIA &lt; 5, |ODI| &lt; 1); the firmware applies them, but check the profile.</source>
        <translation>COMPASS_DIA%1/ODI%1 超出 ArduPilot 自带校准程序接受的范围（0.2 &lt; DIA &lt; 5，|ODI| &lt; 1）；固件仍会应用它们，但请检查校准配置文件。</translation>
    </message>
    <message>
        <source>The field of %1 mGauss is outside ArduPilot&apos;s arming window 185…875 mGauss.</source>
        <translation>%1 mGauss 的磁场超出 ArduPilot 的解锁窗口 185…875 mGauss。</translation>
    </message>
    <message>
        <source>ArduPilot: offsets in mGauss, added before the matrix; they apply after the board rotation (COMPASS_ORIENT, AHRS_ORIENTATION), so the recording&apos;s axes must be those of the rotated field.</source>
        <translation>ArduPilot：零偏以 mGauss 为单位，在矩阵之前加上；它们在板载旋转（COMPASS_ORIENT、AHRS_ORIENTATION）之后生效，因此记录的坐标轴必须是旋转后磁场的坐标轴。</translation>
    </message>
    <message>
        <source>PX4 ignores a change of %1 smaller than %2 (vector norm): on a vehicle holding the defaults these values (%3 from them) do not take effect.</source>
        <translation>PX4 会忽略小于 %2（向量范数）的%1变化：在保持默认值的飞行器上，这些值（与默认值相差 %3）不会生效。</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>零偏</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>比例</translation>
    </message>
    <message>
        <source>off-diagonals</source>
        <translation>非对角元</translation>
    </message>
    <message>
        <source>PX4: offsets in gauss, subtracted before the matrix, in the sensor_mag frame before CAL_MAG%1_ROT; QGroundControl loads the file only into vehicle (MAV_SYS_ID) 1.</source>
        <translation>PX4：零偏以 gauss 为单位，在矩阵之前减去，位于 CAL_MAG%1_ROT 之前的 sensor_mag 坐标系中；QGroundControl 只会把该文件加载到 1 号飞行器（MAV_SYS_ID）。</translation>
    </message>
    <message>
        <source>C header: the profile&apos;s full matrix, output in the profile&apos;s frame and its raw units (%1; × %2 for nT).</source>
        <translation>C 头文件：校准配置文件的完整矩阵，输出在配置文件的坐标系中，单位为其原始单位（%1；× %2 得 nT）。</translation>
    </message>
    <message>
        <source>the profile&apos;s matrix or offset holds a non-finite number</source>
        <translation>校准配置文件的矩阵或零偏含有非有限数</translation>
    </message>
    <message>
        <source>the profile&apos;s matrix is singular: it has no symmetric positive-definite equivalent</source>
        <translation>校准配置文件的矩阵是奇异的：没有对称正定的等效矩阵</translation>
    </message>
    <message>
        <source>ArduPilot compass instance %1 is not 1, 2 or 3</source>
        <translation>ArduPilot 罗盘实例 %1 不是 1、2 或 3</translation>
    </message>
    <message>
        <source>PX4 magnetometer instance %1 is not 0…3</source>
        <translation>PX4 磁强计实例 %1 不在 0…3 之内</translation>
    </message>
    <message>
        <source>Check the axes before using it for a heading.</source>
        <translation>用于计算航向之前请先检查各轴。</translation>
    </message>
    <message>
        <source>At under 0.1° this does not matter.</source>
        <translation>小于 0.1°，这无关紧要。</translation>
    </message>
    <message>
        <source>It does not matter for the field&apos;s magnitude; it matters where the axes must line up with a board or a vehicle: a compass heading from this frame can differ by up to %1°, unless the firmware&apos;s board alignment takes it up.</source>
        <translation>这对磁场大小没有影响；只在各轴必须与电路板或载具对齐时才有影响：由此坐标系得出的罗盘航向最多可相差 %1°，除非固件的板对齐设置补偿了它。</translation>
    </message>
    <message>
        <source>The profile was recorded from %1, not from device id %2: it is another compass&apos;s calibration. Nothing was written.</source>
        <translation>该校准配置文件记录自 %1，而不是设备 ID 为 %2 的罗盘：它是另一个罗盘的校准。未写入任何内容。</translation>
    </message>
    <message>
        <source>PX4 binds a calibration to its compass by CAL_MAGn_ID, and the profile does not say which compass it is: give the compass&apos;s device id (--device-id, as the vehicle&apos;s CAL_MAGn_ID or QGroundControl shows it). Nothing was written.</source>
        <translation>PX4 通过 CAL_MAGn_ID 把校准绑定到对应的罗盘，而校准配置文件没有说明是哪个罗盘：请给出该罗盘的设备 ID（--device-id，即飞行器的 CAL_MAGn_ID 或 QGroundControl 所显示的值）。未写入任何内容。</translation>
    </message>
</context>
<context>
    <name>files</name>
    <message>
        <source>it is a folder</source>
        <translation>它是文件夹</translation>
    </message>
    <message>
        <source>the folder %1 does not exist</source>
        <translation>文件夹 %1 不存在</translation>
    </message>
    <message>
        <source>permission denied</source>
        <translation>权限不足</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2)</source>
        <translation>%1：无法写入（%2）</translation>
    </message>
    <message>
        <source>%1: writing failed (%2); nothing more is written to it</source>
        <translation>%1：写入失败（%2）；不再向其写入任何内容</translation>
    </message>
    <message>
        <source>the disk took %1 of %2 bytes</source>
        <translation>磁盘只写入了 %2 字节中的 %1 字节</translation>
    </message>
    <message>
        <source>%1 after %2 of %3 bytes</source>
        <extracomment>the system&apos;s reason, then how far the writing came</extracomment>
        <translation>%1（已写入 %3 字节中的 %2 字节）</translation>
    </message>
    <message>
        <source>%1; any previous file is unchanged</source>
        <translation>%1；原有文件保持不变</translation>
    </message>
</context>
<context>
    <name>fit</name>
    <message>
        <source>an ellipsoid needs at least 10 samples</source>
        <translation>椭球拟合至少需要 10 个样本</translation>
    </message>
    <message>
        <source>the samples do not move: no ellipsoid to fit</source>
        <translation>样本没有变化：无椭球可拟合</translation>
    </message>
    <message>
        <source>the samples are degenerate (all in one plane or line)</source>
        <translation>样本退化（全部在一个平面或一条直线上）</translation>
    </message>
    <message>
        <source>the samples do not describe an ellipsoid</source>
        <translation>样本不构成椭球</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>the fit did not converge: %1</source>
        <translation>拟合未收敛：%1</translation>
    </message>
    <message>
        <source> and </source>
        <extracomment>joins the names of parameters that trade off: &quot;kx and qx_nT&quot;</extracomment>
        <translation>、</translation>
    </message>
    <message>
        <source>The data can barely tell apart %1.</source>
        <translation>数据几乎无法区分 %1。</translation>
    </message>
    <message>
        <source>The data cannot tell apart %1.</source>
        <translation>数据无法区分 %1。</translation>
    </message>
    <message>
        <source> The field kept one fixed angle to the sensor axis (%1, %2, %3): the sensor was turned about that axis only.</source>
        <translation>磁场与传感器轴 (%1, %2, %3) 保持固定夹角：传感器只绕该轴转动过。</translation>
    </message>
    <message>
        <source> Rotate the sensor about a second axis as well (tip it nose up and down, or roll it) so that the field moves along every sensor axis, or hold the offsets at values measured separately (magbench-cli: --fix-offset X,Y,Z).</source>
        <translation>请再绕第二个轴转动传感器（俯仰或横滚），使磁场沿传感器的每个轴变化，或将零偏固定为单独测得的值（magbench-cli：--fix-offset X,Y,Z）。</translation>
    </message>
    <message>
        <source> Rotate the sensor about a second axis as well (tip it nose up and down, or roll it) so that the field moves along every sensor axis.</source>
        <translation>请再绕第二个轴转动传感器（俯仰或横滚），使磁场沿传感器的每个轴变化。</translation>
    </message>
    <message>
        <source>The orientations covered cannot pin down %1: leaving out one region of them moves each by %2 σ or more (%3 by %4 σ without %5). Turn the sensor into the directions still missing.</source>
        <translation>已覆盖的姿态无法确定 %1：留出其中一个区域会使它们各自变化 %2 σ 或更多（去掉 %5 时 %3 变化 %4 σ）。请将传感器转向仍缺失的方向。</translation>
    </message>
    <message>
        <source>The orientations covered cannot pin down %1: only %2 fix %3. Turn the sensor into the directions still missing.</source>
        <translation>已覆盖的姿态无法确定 %1：只有 %2 能确定 %3。请将传感器转向仍缺失的方向。</translation>
    </message>
    <message>
        <source>%1 (only %2 fix it)</source>
        <translation>%1（只有 %2 能确定它）</translation>
    </message>
    <message>
        <source>%1 (moves by %2, %3 σ, without %4)</source>
        <translation>%1（去掉 %4 时变化 %2，%3 σ）</translation>
    </message>
    <message>
        <source>larger of white-noise and delete-a-block jackknife over %1 stretches of consecutive samples; unstable parameters at least their largest change without an orientation region</source>
        <translation>取白噪声估计与在 %1 段连续样本上的删块刀切法估计中的较大者；不稳定参数至少取其留出一个姿态区域时的最大变化</translation>
    </message>
    <message>
        <source>white noise (independent residuals)</source>
        <translation>白噪声（残差相互独立）</translation>
    </message>
    <message>
        <source>%1 outputs but %2 reference vectors: they must pair up</source>
        <translation>%1 个输出却有 %2 个参考向量：两者必须一一对应</translation>
    </message>
    <message>
        <source>every parameter is held: there is nothing to fit</source>
        <translation>所有参数都已固定：没有可拟合的参数</translation>
    </message>
    <message>
        <source>%1 samples is fewer than the %2 parameters to fit</source>
        <translation>%1 个样本少于要拟合的 %2 个参数</translation>
    </message>
    <message>
        <source>sample %1 is not a finite number</source>
        <translation>第 %1 个样本不是有限数</translation>
    </message>
    <message>
        <source>no starting point: %1</source>
        <translation>没有初值：%1</translation>
    </message>
    <message>
        <source>without %1 the other samples cannot fix the %2 model</source>
        <translation>去掉 %1 后，其余样本无法确定 %2 模型</translation>
    </message>
    <message>
        <source>the samples lie in fewer than two orientation regions, so no region can be left out</source>
        <translation>样本所在的姿态区域少于两个，因此无法留出任何区域</translation>
    </message>
    <message>
        <source>the fit diverged (the model is not finite)</source>
        <translation>拟合发散（模型不是有限值）</translation>
    </message>
    <message>
        <source>the reference field must be a positive number of nT, at most %1 (100 gauss)</source>
        <translation>参考磁场必须是以 nT 为单位的正数，最大 %1（100 gauss）</translation>
    </message>
    <message>
        <source>%1 reference magnitudes for %2 samples: they must pair up</source>
        <translation>%2 个样本却有 %1 个参考模值：两者必须一一对应</translation>
    </message>
    <message>
        <source>reference magnitude %1 (%2) is not a positive number of nT up to %3</source>
        <translation>第 %1 个参考模值（%2）不是不超过 %3 的正 nT 数</translation>
    </message>
    <message>
        <source>the held offsets must be finite, each at most %1 nT</source>
        <translation>固定的零偏必须是有限数，每个最大 %1 nT</translation>
    </message>
    <message>
        <source>no starting point: the samples do not describe an ellipsoid</source>
        <translation>没有初始点：样本不构成椭球</translation>
    </message>
    <message>
        <source>not converged: stalled along a direction the data hardly fix (the last %1 iterations gained less than 1 in χ², %2 σ still to go)</source>
        <translation>未收敛：沿数据几乎无法确定的方向停滞（最近 %1 次迭代 χ² 的改善不足 1，仍差 %2 σ）</translation>
    </message>
    <message>
        <source>not converged after %1 iterations: the step still to go is %2 σ</source>
        <translation>%1 次迭代后仍未收敛：剩余步长为 %2 σ</translation>
    </message>
    <message>
        <source>not converged: no step lowers the cost, with %1 σ still to go</source>
        <translation>未收敛：没有任何步长能降低代价，仍差 %1 σ</translation>
    </message>
</context>
<context>
    <name>gates</name>
    <message>
        <source>orientation coverage</source>
        <translation>姿态覆盖率</translation>
    </message>
    <message>
        <source>The share of the 100 equal-area cells of field directions that hold a sample: a fit sees the sensor&apos;s errors only in the directions it was turned into.</source>
        <translation>磁场方向的 100 个等面积单元中含有样本的比例：拟合只能看到传感器在它转到过的方向上的误差。</translation>
    </message>
    <message>
        <source>Turn the sensor into the directions still empty on the map (follow the ring).</source>
        <translation>将传感器转向图上仍为空的方向（跟随圆环）。</translation>
    </message>
    <message>
        <source>residual rms</source>
        <translation>残差均方根</translation>
    </message>
    <message>
        <source>How far the corrected |B| scatters about the fitted field: noise, vibration and magnetic disturbances the model cannot explain.</source>
        <translation>校正后的 |B| 围绕拟合磁场的离散程度：模型无法解释的噪声、振动和磁干扰。</translation>
    </message>
    <message>
        <source>Move away from iron, steel benches, motors and electronics; hold the sensor steadier; or try the robust loss.</source>
        <translation>远离铁器、钢制工作台、电机和电子设备；把传感器拿稳一些；或者试试稳健损失函数。</translation>
    </message>
    <message>
        <source>field magnitude</source>
        <translation>磁场强度</translation>
    </message>
    <message>
        <source>The fitted field strength must be one the Earth has (22–67 µT unless the bench says otherwise).</source>
        <translation>拟合出的磁场强度必须是地磁场可能的值（22–67 µT，除非校准台另有设定）。</translation>
    </message>
    <message>
        <source>Check the reference field in the bench settings and the input units of the sensor.</source>
        <translation>检查校准台设置中的参考磁场和传感器的输入单位。</translation>
    </message>
    <message>
        <source>largest offset</source>
        <translation>最大零偏</translation>
    </message>
    <message>
        <source>The hard-iron offset must lie within the sensor&apos;s range, or the samples saturate.</source>
        <translation>硬磁零偏必须在传感器量程之内，否则样本会饱和。</translation>
    </message>
    <message>
        <source>Take magnets and magnetised tools away from the sensor, or check the units.</source>
        <translation>把磁铁和带磁的工具从传感器旁拿开，或检查单位。</translation>
    </message>
    <message>
        <source>matrix condition</source>
        <translation>矩阵条件数</translation>
    </message>
    <message>
        <source>The soft-iron correction must be a mild, positive definite matrix: a large ratio of its largest to its smallest stretch means the fit is unsure or the sensor is near magnetised parts.</source>
        <translation>软磁校正必须是温和的正定矩阵：其最大与最小伸缩之比很大，说明拟合不可靠，或传感器靠近带磁部件。</translation>
    </message>
    <message>
        <source>Cover more directions; look for a magnetised part near the sensor.</source>
        <translation>覆盖更多方向；检查传感器附近是否有带磁部件。</translation>
    </message>
    <message>
        <source>largest parameter correlation</source>
        <translation>最大参数相关系数</translation>
    </message>
    <message>
        <source>No two fitted parameters may trade off against each other: a correlation near 1 means the samples cannot tell them apart.</source>
        <translation>任意两个拟合参数都不能相互抵换：相关系数接近 1 说明样本无法区分它们。</translation>
    </message>
    <message>
        <source>Turn the sensor through more directions, in all three steps.</source>
        <translation>在全部三个步骤中，把传感器转过更多方向。</translation>
    </message>
    <message>
        <source>stable across orientations</source>
        <translation>跨姿态稳定</translation>
    </message>
    <message>
        <source>Every parameter stays within 3σ when one orientation region is left out of the fit.</source>
        <translation>拟合中留出任一姿态区域时，每个参数的变化都在 3σ 之内。</translation>
    </message>
    <message>
        <source>Turn the sensor into the directions still missing, so that no region carries the fit alone.</source>
        <translation>将传感器转向仍缺失的方向，使拟合不依赖于任何单个区域。</translation>
    </message>
    <message>
        <source>samples used</source>
        <translation>已用样本</translation>
    </message>
    <message>
        <source>Enough samples, each in a new direction, carry the fit (those the robust loss down-weights do not count).</source>
        <translation>要有足够多、每个都在新方向上的样本支撑拟合（被稳健损失降权的样本不计）。</translation>
    </message>
    <message>
        <source>Keep turning: a sample is kept only when its direction is new.</source>
        <translation>请继续转动：只有方向是新的样本才会被保留。</translation>
    </message>
    <message>
        <source>turn the sensor into the directions still missing</source>
        <translation>将传感器转向仍缺失的方向</translation>
    </message>
    <message>
        <source>move the sensor away from iron and electronics, hold it steadier, or try the robust loss</source>
        <translation>让传感器远离铁器和电子设备，拿稳一些，或试试稳健损失函数</translation>
    </message>
    <message>
        <source>check the reference field</source>
        <translation>检查参考磁场</translation>
    </message>
    <message>
        <source>check the units (--units)</source>
        <translation>检查单位（--units）</translation>
    </message>
    <message>
        <source>the offset exceeds the sensor&apos;s range: a magnet nearby, or wrong units</source>
        <translation>零偏超出传感器量程：附近有磁铁，或单位有误</translation>
    </message>
    <message>
        <source>the soft-iron correction is extreme: check the coverage, or a magnetised part near the sensor</source>
        <translation>软磁校正过于极端：检查覆盖率，或传感器附近的带磁部件</translation>
    </message>
    <message>
        <source>the correction matrix is not positive definite (determinant %1): the fit collapsed</source>
        <translation>校正矩阵不是正定的（行列式 %1）：拟合已崩塌</translation>
    </message>
    <message>
        <source>parameters trade off: turn through more directions</source>
        <translation>参数相互抵换：请转过更多方向</translation>
    </message>
    <message>
        <source>undetermined: %1</source>
        <translation>无法确定：%1</translation>
    </message>
    <message>
        <source>poorly determined: %1 — turn the sensor into the directions still missing</source>
        <translation>确定得不好：%1 — 将传感器转向仍缺失的方向</translation>
    </message>
    <message>
        <source>the samples lie in fewer than two orientation regions: nothing to check the parameters against</source>
        <translation>样本所在的姿态区域少于两个：没有可用来检验参数的数据</translation>
    </message>
    <message>
        <source>record more samples while turning (%1 of %2 recorded)</source>
        <translation>转动时多采集一些样本（已记录 %2 个，用了 %1 个）</translation>
    </message>
    <message>
        <source>%1: %2 (needs %3)</source>
        <extracomment>&quot;orientation coverage: 56.0 % (needs ≥ 70.0 %)&quot;</extracomment>
        <translation>%1: %2（要求 %3）</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <extracomment>a range of a gate: &quot;22000 nT to 67000 nT&quot; (no ellipsis: it read as text cut off)</extracomment>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>the correction scales the samples by %1, outside 1/%2 to %2 for any sensor: the input units are wrong (a guess?) or the reference field is; give the units</source>
        <translation>校正把样本缩放了 %1 倍，超出任何传感器的 1/%2 到 %2：输入单位有误（是猜测的吗？）或参考磁场有误；请给出单位</translation>
    </message>
</context>
<context>
    <name>history</name>
    <message>
        <source>no calibration history is open</source>
        <translation>没有打开的校准历史</translation>
    </message>
    <message>
        <source>the profile has no sensor id; the history files calibrations by sensor</source>
        <translation>校准配置文件没有传感器编号；校准历史按传感器归档</translation>
    </message>
    <message>
        <source>the profile has no valid creation time (&quot;created&quot;); the history orders by it</source>
        <translation>校准配置文件没有有效的创建时间（&quot;created&quot;）；校准历史按它排序</translation>
    </message>
    <message>
        <source>the profile has %1 parameter names but %2 values and %3 uncertainties</source>
        <translation>校准配置文件有 %1 个参数名，却有 %2 个值和 %3 个不确定度</translation>
    </message>
    <message>
        <source>the profile names a parameter twice</source>
        <translation>校准配置文件中有参数名重复</translation>
    </message>
    <message>
        <source>cannot store the calibration: %1</source>
        <translation>无法保存该校准：%1</translation>
    </message>
    <message>
        <source>cannot store the calibration</source>
        <translation>无法保存该校准</translation>
    </message>
    <message>
        <source>%1: the database gave no id for it</source>
        <translation>%1：数据库没有为其分配编号</translation>
    </message>
    <message>
        <source>%1: parameter %2: %3</source>
        <translation>%1：参数 %2：%3</translation>
    </message>
    <message>
        <source>cannot list the sensors</source>
        <translation>无法列出传感器</translation>
    </message>
    <message>
        <source>cannot list the calibrations of %1</source>
        <translation>无法列出 %1 的校准</translation>
    </message>
    <message>
        <source>cannot read calibration %1</source>
        <translation>无法读取校准 %1</translation>
    </message>
    <message>
        <source>there is no calibration %1 in the %2</source>
        <translation>%2 中没有校准 %1</translation>
    </message>
    <message>
        <source>%1: its stored profile is not JSON (%2)</source>
        <translation>%1：其保存的校准配置文件不是 JSON（%2）</translation>
    </message>
    <message>
        <source>cannot compare</source>
        <translation>无法比较</translation>
    </message>
    <message>
        <source>cannot compare %1 and %2</source>
        <translation>无法比较 %1 和 %2</translation>
    </message>
    <message>
        <source>cannot read the drift of %1 of %2</source>
        <translation>无法读取 %2 的 %1 的漂移</translation>
    </message>
    <message>
        <source>cannot list the parameters of %1</source>
        <translation>无法列出 %1 的参数</translation>
    </message>
    <message>
        <source>the Qt %1 driver (%2) is not available%3: install the Debian package %4</source>
        <translation>Qt 的 %1 驱动（%2）不可用%3：请安装 Debian 软件包 %4</translation>
    </message>
    <message>
        <source>its plugin did not load: %1</source>
        <translation>其插件未能加载：%1</translation>
    </message>
    <message>
        <source>cannot connect to the %1: %2</source>
        <translation>无法连接到%1：%2</translation>
    </message>
    <message>
        <source>cannot open the %1: %2</source>
        <translation>无法打开%1：%2</translation>
    </message>
    <message>
        <source>expected postgresql://user@host:port/dbname</source>
        <translation>应为 postgresql://user@host:port/dbname</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a valid PostgreSQL URL (%2); %3</source>
        <translation>“%1”不是有效的 PostgreSQL URL（%2）；%3</translation>
    </message>
    <message>
        <source>&quot;%1&quot; names no database; %2</source>
        <translation>“%1”没有指明数据库；%2</translation>
    </message>
    <message>
        <source>PostgreSQL option &quot;%1=%2&quot; cannot be used</source>
        <translation>不能使用 PostgreSQL 选项“%1=%2”</translation>
    </message>
    <message>
        <source>the local socket</source>
        <translation>本地套接字</translation>
    </message>
    <message>
        <source>PostgreSQL database &quot;%1&quot; on %2%3</source>
        <translation>%2%3 上的 PostgreSQL 数据库“%1”</translation>
    </message>
    <message>
        <source>PostgreSQL database &quot;%1&quot; on %2%3 as %4</source>
        <translation>%2%3 上的 PostgreSQL 数据库“%1”（用户 %4）</translation>
    </message>
    <message>
        <source>cannot create the directory %1 for the calibration history</source>
        <translation>无法为校准历史创建目录 %1</translation>
    </message>
    <message>
        <source>%1: %2 is a file, not a directory</source>
        <translation>%1：%2 是文件，不是目录</translation>
    </message>
    <message>
        <source>%1: the directory %2 does not exist</source>
        <translation>%1：目录 %2 不存在</translation>
    </message>
    <message>
        <source>%1 is a directory, not a history database</source>
        <translation>%1 是目录，不是校准历史数据库</translation>
    </message>
    <message>
        <source>cannot create %1: the directory %2 is not writable</source>
        <translation>无法创建 %1：目录 %2 不可写</translation>
    </message>
    <message>
        <source>%1 cannot be read (%2)</source>
        <translation>无法读取 %1（%2）</translation>
    </message>
    <message>
        <source>%1 is not a calibration history (not an SQLite database)</source>
        <translation>%1 不是校准历史（不是 SQLite 数据库）</translation>
    </message>
    <message>
        <source>SQLite database %1</source>
        <translation>SQLite 数据库 %1</translation>
    </message>
    <message>
        <source>cannot create the tables: %1</source>
        <translation>无法创建数据表：%1</translation>
    </message>
    <message>
        <source>cannot read the schema version</source>
        <translation>无法读取数据库结构版本</translation>
    </message>
    <message>
        <source>it was written by a newer MagBench (schema version %1; this one reads up to %2)</source>
        <translation>它由更新版本的 MagBench 写入（结构版本 %1；本版本最高只能读取 %2）</translation>
    </message>
    <message>
        <source>cannot write the schema version</source>
        <translation>无法写入数据库结构版本</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: PostgreSQL is given as a URL, postgresql://user@host:port/dbname</source>
        <translation>“%1”：PostgreSQL 须以 URL 给出，postgresql://user@host:port/dbname</translation>
    </message>
    <message>
        <source>the database is locked by another program (%1); try again when it has finished</source>
        <translation>数据库被另一个程序锁定（%1）；请等它结束后重试</translation>
    </message>
    <message>
        <source>the database cannot be written (%1)</source>
        <translation>数据库无法写入（%1）</translation>
    </message>
    <message>
        <source>the file is not a MagBench history database (%1)</source>
        <translation>该文件不是 MagBench 校准历史数据库（%1）</translation>
    </message>
    <message>
        <source>unknown database error</source>
        <translation>未知的数据库错误</translation>
    </message>
    <message>
        <source>the %1 is damaged (%2): nothing is written to it, and what is read from it may be incomplete. Restore the history from a copy (magbench-cli history backup COPY makes one of a sound history), or save what can still be read into a new file with magbench-cli history backup NEW.sqlite (or &quot;sqlite3 %3 .recover | sqlite3 NEW.sqlite&quot;) and use that</source>
        <translation>%1已损坏（%2）：不会再向其写入，从中读出的内容可能不完整。请从副本恢复校准历史（magbench-cli history backup COPY 可为完好的校准历史制作副本），或用 magbench-cli history backup NEW.sqlite（或“sqlite3 %3 .recover | sqlite3 NEW.sqlite”）把仍可读出的内容保存到新文件，然后改用该文件</translation>
    </message>
    <message>
        <source>cannot read the table %1</source>
        <translation>无法读取表 %1</translation>
    </message>
    <message>
        <source>the %1 is backed up by its server (pg_dump), not by MagBench</source>
        <translation>%1由其服务器备份（pg_dump），而不是由 MagBench 备份</translation>
    </message>
    <message>
        <source>the backup needs a file name</source>
        <translation>备份需要一个文件名</translation>
    </message>
    <message>
        <source>%1 is the history itself: a backup goes into another file</source>
        <translation>%1 就是校准历史本身：备份须写入另一个文件</translation>
    </message>
    <message>
        <source>%1 already exists: a backup never replaces a file; give a new name</source>
        <translation>%1 已存在：备份从不覆盖文件；请给出新的文件名</translation>
    </message>
    <message>
        <source>cannot back up the %1 to %2</source>
        <translation>无法把%1备份到 %2</translation>
    </message>
    <message>
        <source>cannot read the schema</source>
        <translation>无法读取数据库结构</translation>
    </message>
    <message>
        <source>the integrity check gave no answer</source>
        <translation>完整性检查没有给出结果</translation>
    </message>
    <message>
        <source>cannot lock the history</source>
        <translation>无法锁定校准历史</translation>
    </message>
    <message>
        <source>the database is damaged (%1)</source>
        <translation>数据库已损坏（%1）</translation>
    </message>
    <message>
        <source>%1 is in the shared history but cannot be removed from the queue; it will not be stored twice</source>
        <translation>%1 已在共享校准历史中，但无法从队列中移除；它不会被重复保存</translation>
    </message>
    <message>
        <source>the shared history cannot be reached (%1), and the queue folder %2 cannot be made: the calibration is not filed</source>
        <translation>无法连接共享校准历史（%1），且无法创建队列文件夹 %2：该校准未归档</translation>
    </message>
    <message>
        <source>the shared history cannot be reached (%1), and the calibration cannot be queued: %2</source>
        <translation>无法连接共享校准历史（%1），且该校准无法加入队列：%2</translation>
    </message>
    <message>
        <source>the profile %1 is in the history already, as calibration %2 of sensor %3, not of %4: a profile whose sensor id was changed is not another calibration (calibrate again)</source>
        <translation>校准配置文件 %1 已在校准历史中，是传感器 %3 的第 %2 号校准，而不是 %4 的：改过传感器编号的校准配置文件并不是另一次校准（请重新校准）</translation>
    </message>
    <message>
        <source>cannot list the names in %1</source>
        <translation>无法列出 %1 中的名称</translation>
    </message>
    <message>
        <source>cannot read the values of %1</source>
        <translation>无法读取 %1 的值</translation>
    </message>
    <message>
        <source>cannot count the calibrations</source>
        <translation>无法统计校准次数</translation>
    </message>
    <message>
        <source>cannot read the statistics of the gates</source>
        <translation>无法读取质量门限的统计</translation>
    </message>
    <message>
        <source>cannot read the statistics of the parameters</source>
        <translation>无法读取参数的统计</translation>
    </message>
    <message>
        <source>cannot read the sensors&apos; due dates</source>
        <translation>无法读取传感器的到期日期</translation>
    </message>
    <message>
        <source>cannot compare the sensors&apos; calibrations</source>
        <translation>无法比较传感器的各次校准</translation>
    </message>
    <message>
        <source>in date</source>
        <translation>有效期内</translation>
    </message>
    <message>
        <source>due soon</source>
        <translation>即将到期</translation>
    </message>
    <message>
        <source>overdue</source>
        <translation>已逾期</translation>
    </message>
    <message>
        <source>never passed: due now</source>
        <translation>从未通过：现已到期</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>已判废</translation>
    </message>
    <message>
        <source>cannot read the calibrations to migrate</source>
        <translation>无法读取待迁移的校准</translation>
    </message>
    <message>
        <source>cannot file calibration %1</source>
        <translation>无法归档校准 %1</translation>
    </message>
    <message>
        <source>cannot bring the history from schema version 1 to 2: %1</source>
        <translation>无法将校准历史从结构版本 1 升级到版本 2：%1</translation>
    </message>
    <message>
        <source>the period ends (until %1) before it starts (since %2): give an until on or after the since</source>
        <translation>时间段的结束（截至 %1）早于开始（自 %2 起）：结束日期不能早于开始日期</translation>
    </message>
    <message>
        <source>the calibration interval must be 1 to %1 days, not %2</source>
        <translation>校准周期必须为 1 至 %1 天，而不是 %2</translation>
    </message>
    <message>
        <source>&quot;due soon&quot; must be 0 to %1 days ahead, not %2</source>
        <translation>“即将到期”的提前天数必须为 0 至 %1 天，而不是 %2</translation>
    </message>
    <message>
        <source>cannot list the lots</source>
        <translation>无法列出批次</translation>
    </message>
    <message>
        <source>no calibration of lot &quot;%1&quot; %2</source>
        <translation>批次“%1”%2都没有校准</translation>
    </message>
    <message>
        <source>there is no lot &quot;%1&quot; in the %2: nothing to count (the lots: %3)</source>
        <translation>%2 中没有批次“%1”：无可统计（现有批次：%3）</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>no calibration without a lot %1</source>
        <translation>%1都没有不属于任何批次的校准</translation>
    </message>
    <message>
        <source>no calibration in the %1 %2</source>
        <translation>%1 中%2都没有校准</translation>
    </message>
    <message>
        <source>a histogram has 1 to 200 bins, not %1</source>
        <translation>直方图的区间数须为 1 至 200，而不是 %1</translation>
    </message>
    <message>
        <source>cannot read the distribution of %1</source>
        <translation>无法读取 %1 的分布</translation>
    </message>
    <message>
        <source>%1 — below %2: not capable</source>
        <translation>%1 — 低于 %2：能力不足</translation>
    </message>
    <message>
        <source>no Cpk: fewer than 2 values</source>
        <translation>无 Cpk：数值少于 2 个</translation>
    </message>
    <message>
        <source>no Cpk: no spread (σ = 0)</source>
        <translation>无 Cpk：没有离散（σ = 0）</translation>
    </message>
    <message>
        <source>no Cpk: no threshold</source>
        <translation>无 Cpk：没有门限值</translation>
    </message>
    <message>
        <source>the history stopped answering: %1</source>
        <translation>校准历史已停止响应：%1</translation>
    </message>
    <message>
        <source>between %1 and %2</source>
        <translation>在 %1 至 %2 期间</translation>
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
        <source>at any time</source>
        <translation>任何时候</translation>
    </message>
    <message>
        <source>%1 cannot be sent (%2): moved to %3, the others are sent</source>
        <translation>%1 无法发送（%2）：已移至 %3，其余的照常发送</translation>
    </message>
</context>
<context>
    <name>language</name>
    <message>
        <source>no MagBench translation for &quot;%1&quot; in this program</source>
        <translation>本程序中没有 MagBench 的“%1”翻译</translation>
    </message>
    <message>
        <source>the translation %1 does not load</source>
        <translation>翻译 %1 无法加载</translation>
    </message>
</context>
<context>
    <name>line</name>
    <message>
        <source>it is not a JSON object ({&quot;certificate&quot;: true})</source>
        <translation>它不是 JSON 对象（{&quot;certificate&quot;: true}）</translation>
    </message>
    <message>
        <source>No sensor id: scan the sensor&apos;s barcode or type its serial number, then Enter.</source>
        <translation>没有传感器标识：请扫描传感器的条码或输入其序列号，然后按回车。</translation>
    </message>
    <message>
        <source>The sensor id holds a control character (a scanner set to send a tab or a prefix?): not taken. Scan or type it again.</source>
        <translation>传感器标识含有控制字符（扫描枪是否设置成了发送制表符或前缀？）：未采用。请重新扫描或输入。</translation>
    </message>
    <message>
        <source>The sensor id is %1 characters long, more than %2: two scans run together? Scan it again.</source>
        <translation>传感器标识长 %1 个字符，超过 %2 个：是否两次扫描连在了一起？请重新扫描。</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a policy key (certificate: true/false, certificate_dir: a folder, write_device: true/false, decision_rule: simple/guarded)</source>
        <translation>“%1”不是策略的键（certificate: true/false，certificate_dir: 文件夹，write_device: true/false，decision_rule: simple/guarded）</translation>
    </message>
</context>
<context>
    <name>magbench::BenchController</name>
    <message>
        <source>%1 Reconnecting to %2 (attempt %3): the %4 samples so far are kept. Disconnect to stop waiting.</source>
        <translation>%1 正在重新连接 %2（第 %3 次尝试）：已有的 %4 个样本会保留。断开连接即可停止等待。</translation>
    </message>
    <message>
        <source>the simulated magnetometer</source>
        <translation>模拟磁强计</translation>
    </message>
    <message>
        <source>Stopped waiting for the port.</source>
        <translation>已停止等待串口。</translation>
    </message>
</context>
<context>
    <name>magbench::CalibrationWriter</name>
    <message>
        <source>The calibration could not be sent: the port is not open.</source>
        <translation>无法发送校准：串口未打开。</translation>
    </message>
    <message>
        <source>The calibration could not be sent: the port does not take data.</source>
        <translation>无法发送校准：串口不接收数据。</translation>
    </message>
    <message>
        <source>%1 (its echo %2 s ago)</source>
        <translation>%1（其回显在 %2 秒前）</translation>
    </message>
    <message>
        <source>Reading what the device holds (up to %1 s)…</source>
        <translation>正在读取设备当前保存的校准（最多 %1 秒）…</translation>
    </message>
    <message>
        <source>Already held: nothing changed. The device echoes this calibration already (largest difference %1, within its printed decimals), so nothing was sent and its memory was not rewritten.</source>
        <translation>已保存：没有任何改动。设备已回显此校准（最大差值 %1，在其打印的小数位以内），因此未发送任何数据，其存储器也未被重写。</translation>
    </message>
    <message>
        <source>The port closed after the calibration was sent (sends: %1).</source>
        <translation>校准发送后端口已关闭（发送次数：%1）。</translation>
    </message>
    <message>
        <source>Writing the calibration (attempt %1 of %2); waiting up to %3 s for the device&apos;s echo…</source>
        <translation>正在写入校准（第 %1 次尝试，共 %2 次）；最多等待 %3 秒设备的回显…</translation>
    </message>
    <message>
        <source>the old values</source>
        <translation>旧值</translation>
    </message>
    <message>
        <source>It replaced: %1.</source>
        <translation>它替换了：%1。</translation>
    </message>
    <message>
        <source>Not written: the link was lost (%1).</source>
        <translation>未写入：连接已断开（%1）。</translation>
    </message>
    <message>
        <source>Not confirmed: the link was lost (%1) after the calibration was sent (sends: %2); whether the device stored it is not known.</source>
        <translation>未确认：校准发送后连接断开（%1）（发送次数：%2）；设备是否已保存未知。</translation>
    </message>
    <message>
        <source>nothing at all (not a byte)</source>
        <translation>什么也没有（一个字节也没有）</translation>
    </message>
    <message>
        <source>samples: %1</source>
        <translation>样本：%1</translation>
    </message>
    <message>
        <source>no Cal1:/Cal2: line</source>
        <translation>没有 Cal1:/Cal2: 行</translation>
    </message>
    <message>
        <source>%1 bytes — %2</source>
        <translation>%1 字节 — %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>，</translation>
    </message>
    <message>
        <source>No matching echo within %1 s: sending again.</source>
        <translation>%1 秒内没有一致的回显：重新发送。</translation>
    </message>
    <message>
        <source>What it held before is not known: it echoed no whole Cal1:/Cal2: pair in the %1 s before the write.</source>
        <translation>之前保存的校准未知：写入前 %1 秒内设备没有回显完整的 Cal1:/Cal2: 对。</translation>
    </message>
    <message>
        <source>A later line takes the match back (%1): waiting on.</source>
        <translation>后来的一行推翻了匹配（%1）：继续等待。</translation>
    </message>
    <message>
        <source>Confirmed: the device echoed the calibration %1 s after it was sent (attempt 1 of %2; largest difference %3, within its printed decimals).</source>
        <translation>已确认：设备在发送后 %1 秒回显了该校准（第 1 次尝试，共 %2 次；最大差值 %3，在其打印的小数位以内）。</translation>
    </message>
    <message>
        <source>Confirmed: the device echoed the calibration %1 s after it was first sent, %2 s after the last of %3 sends (attempt %3 of %4; largest difference %5, within its printed decimals). No echo came within %6 s of the earlier sends, so it may have stored the same packet up to %3 times.</source>
        <translation>已确认：设备在首次发送后 %1 秒、在 %3 次发送的最后一次之后 %2 秒回显了该校准（第 %3 次尝试，共 %4 次；最大差值 %5，在其打印的小数位以内）。之前的发送在 %6 秒内都没有回显，因此它可能把同一数据包存储了多达 %3 次。</translation>
    </message>
    <message>
        <source>Its next Cal1:/Cal2: echo said the same.</source>
        <translation>它的下一次 Cal1:/Cal2: 回显也相同。</translation>
    </message>
    <message>
        <source>No line in the %1 s after said otherwise.</source>
        <translation>之后 %1 秒内没有任何一行与之矛盾。</translation>
    </message>
    <message numerus="yes">
        <source>An earlier match was taken back by a later line %n time(s).</source>
        <translation>
            <numerusform>先前的匹配被后来的一行推翻了 %n 次。</numerusform>
        </translation>
    </message>
    <message>
        <source>Its accelerometer and gyro offsets were kept as it echoed them (%1, %2, %3 / %4, %5, %6).</source>
        <translation>它的加速度计和陀螺仪零偏按其回显保留（%1, %2, %3 / %4, %5, %6）。</translation>
    </message>
    <message>
        <source>Its accelerometer and gyro offsets were set to zero: it echoed none before the write (listen longer to keep them).</source>
        <translation>它的加速度计和陀螺仪零偏被设为零：写入前它没有回显任何值（监听更久即可保留）。</translation>
    </message>
    <message>
        <source>%1 ×0</source>
        <translation>%1 ×0</translation>
    </message>
    <message>
        <source>%1 ×%2 (the latest matching)</source>
        <translation>%1 ×%2（最新一行匹配）</translation>
    </message>
    <message>
        <source>%1 ×%2 (the latest: %3)</source>
        <translation>%1 ×%2（最新一行：%3）</translation>
    </message>
    <message>
        <source>Not confirmed: the calibration was sent (sends: %1), and no matching Cal1:/Cal2: echo came within %2 s of the last (the latest Cal1: and the latest Cal2: must both repeat it). Heard since the first send: %3. The device may not run NXPMotionSense/Adafruit calibration firmware, or echo more slowly than that.</source>
        <translation>未确认：校准已发送（发送次数：%1），但最后一次发送后 %2 秒内没有匹配的 Cal1:/Cal2: 回显（最新的 Cal1: 和最新的 Cal2: 必须都复述它）。首次发送以来收到：%3。设备可能没有运行 NXPMotionSense/Adafruit 校准固件，或者回显比这更慢。</translation>
    </message>
</context>
<context>
    <name>magbench::DeviceSession</name>
    <message>
        <source>%1 baud</source>
        <translation>%1 波特</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1，%2</translation>
    </message>
    <message>
        <source>finding the baud rate: trying %1 (%2 of %3)</source>
        <translation>正在查找波特率：尝试 %1（第 %2 个，共 %3 个）</translation>
    </message>
    <message>
        <source>%1 at %2, no sample yet</source>
        <translation>%1，%2，尚无样本</translation>
    </message>
    <message>
        <source>detecting the format at %1</source>
        <translation>正在以 %1 检测数据格式</translation>
    </message>
    <message>
        <source>none decode as %1</source>
        <translation>没有一个能按 %1 解码</translation>
    </message>
    <message>
        <source>in no format MagBench knows</source>
        <translation>不属于 MagBench 已知的任何格式</translation>
    </message>
    <message>
        <source>Bytes arrive (%1 B/s at %2 baud) but %3 — check the baud rate and the format.</source>
        <translation>有字节到达（%1 B/s，%2 波特），但%3 — 请检查波特率和数据格式。</translation>
    </message>
    <message>
        <source>%1 (guessed)</source>
        <translation>%1（推测）</translation>
    </message>
    <message>
        <source>units taken as nT (%1)</source>
        <translation>单位按 nT 处理（%1）</translation>
    </message>
    <message>
        <source>Every rate from 9 600 to 921 600 baud was tried; MagBench tries them again.</source>
        <translation>从 9 600 到 921 600 波特的每种速率都已尝试；MagBench 会再试一遍。</translation>
    </message>
    <message>
        <source>At %1 baud nothing decodes; trying %2 baud (%3 of %4).</source>
        <translation>%1 波特下无法解码；正在尝试 %2 波特（第 %3 个，共 %4 个）。</translation>
    </message>
    <message>
        <source>given</source>
        <translation>给定</translation>
    </message>
    <message>
        <source>%1 (confidence %2)</source>
        <translation>%1（置信度 %2）</translation>
    </message>
</context>
<context>
    <name>magbench::ParameterWriter</name>
    <message>
        <source>%1 = %2 cannot be sent (a parameter is a name of at most 16 characters and a finite number): nothing was sent.</source>
        <translation>%1 = %2 无法发送（参数由不超过 16 个字符的名称和一个有限数组成）：未发送任何内容。</translation>
    </message>
    <message>
        <source>No ArduPilot or PX4 vehicle has answered on this link: nothing was sent.</source>
        <translation>此连接上没有 ArduPilot 或 PX4 飞行器应答：未发送任何内容。</translation>
    </message>
    <message>
        <source>No parameters to write: nothing was sent.</source>
        <translation>没有要写入的参数：未发送任何内容。</translation>
    </message>
    <message>
        <source>Reading the %1 parameters the vehicle holds now…</source>
        <translation>正在读取飞行器当前保存的 %1 个参数…</translation>
    </message>
    <message>
        <source>The vehicle does not have %1 (it did not answer %2 requests): nothing was sent.</source>
        <translation>飞行器没有 %1（%2 次请求均未应答）：未发送任何内容。</translation>
    </message>
    <message>
        <source>%1: sent %2, the vehicle answered %3 (%4 tries)</source>
        <translation>%1：发送 %2，飞行器应答 %3（尝试 %4 次）</translation>
    </message>
    <message>
        <source>%1: sent %2, the vehicle did not answer (%3 tries)</source>
        <translation>%1：发送 %2，飞行器未应答（尝试 %3 次）</translation>
    </message>
    <message>
        <source>Not confirmed: %1. Putting back what was changed…</source>
        <translation>未确认：%1。正在恢复已更改的参数…</translation>
    </message>
    <message>
        <source>Writing %1 parameters…</source>
        <translation>正在写入 %1 个参数…</translation>
    </message>
    <message>
        <source>Reading them back…</source>
        <translation>正在回读参数…</translation>
    </message>
    <message>
        <source>Written and confirmed by read-back: all %1 parameters.</source>
        <translation>已写入并经回读确认：全部 %1 个参数。</translation>
    </message>
    <message>
        <source>Not confirmed: %1. Every parameter that was sent is back as it was, confirmed by read-back: the vehicle holds its old calibration.</source>
        <translation>未确认：%1。已发送的每个参数都已恢复原值，并经回读确认：飞行器保存的仍是原来的校准。</translation>
    </message>
    <message>
        <source>Not confirmed: %1. %2 could not be put back: the vehicle may hold a mix of the old and the new calibration; write again or restore them by hand.</source>
        <translation>未确认：%1。%2 无法恢复：飞行器保存的可能是新旧校准的混合；请重新写入，或手动恢复这些参数。</translation>
    </message>
</context>
<context>
    <name>magbench::VehicleLink</name>
    <message>
        <source>No vehicle HEARTBEAT in %1 s: this MAVLink stream has no autopilot to ask for its compass parameters, so its samples are taken as sent.</source>
        <translation>%1 秒内没有收到飞行器的 HEARTBEAT：此 MAVLink 数据流中没有可查询罗盘参数的飞控，因此样本按发送的原样采用。</translation>
    </message>
    <message>
        <source>The vehicle&apos;s autopilot (MAV_AUTOPILOT %1) is neither ArduPilot nor PX4: its compass parameters are not known to MagBench, so the samples are taken as it sends them and nothing can be written.</source>
        <translation>飞行器的飞控（MAV_AUTOPILOT %1）既不是 ArduPilot 也不是 PX4：MagBench 不了解它的罗盘参数，因此样本按其发送的原样采用，且无法写入任何内容。</translation>
    </message>
    <message>
        <source>The correction %1 applies to compass %2 could not be read (%3): its samples are taken as the vehicle reports them, with that correction in them.</source>
        <translation>无法读取 %1 对罗盘 %2 施加的校正（%3）：其样本按飞行器报告的原样采用，其中已包含该校正。</translation>
    </message>
    <message>
        <source>The vehicle did not give compass %1&apos;s device id (%2): a calibration of it cannot be tied to its sensor.</source>
        <translation>飞行器没有给出罗盘 %1 的设备 ID（%2）：它的校准无法与其传感器对应起来。</translation>
    </message>
    <message>
        <source>MAVLink at %1 baud: waiting for the vehicle&apos;s HEARTBEAT</source>
        <translation>MAVLink，%1 波特：正在等待飞行器的 HEARTBEAT</translation>
    </message>
    <message>
        <source>%1 over MAVLink at %2 baud: reading its compass parameters</source>
        <translation>%1，经 MAVLink，%2 波特：正在读取其罗盘参数</translation>
    </message>
    <message>
        <source>%1 over MAVLink at %2 baud</source>
        <translation>%1，经 MAVLink，%2 波特</translation>
    </message>
    <message>
        <source>%1&apos;s magnetometer in mgauss (1 mgauss = 100 nT), with the vehicle&apos;s own correction taken off: the sensor&apos;s field</source>
        <translation>%1 的磁力计读数，单位 mgauss（1 mgauss = 100 nT），已去除飞行器自身的校正：即传感器本身的磁场</translation>
    </message>
    <message>
        <source>%1&apos;s magnetometer in mgauss (1 mgauss = 100 nT), as the vehicle reports it</source>
        <translation>%1 的磁力计读数，单位 mgauss（1 mgauss = 100 nT），为飞行器报告的原样</translation>
    </message>
</context>
<context>
    <name>model</name>
    <message>
        <source>offset</source>
        <translation>offset（仅硬铁偏置）</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>scale（偏置与各轴比例）</translation>
    </message>
    <message>
        <source>paper9</source>
        <translation>paper9（论文九参数模型）</translation>
    </message>
    <message>
        <source>affine12</source>
        <translation>affine12（十二参数仿射）</translation>
    </message>
</context>
<context>
    <name>output</name>
    <message>
        <source>%1 is not a regular file (a pipe, device or socket): it is not read, as it may never end or never begin; save the stream to a file first (magbench-cli record)</source>
        <translation>%1 不是普通文件（而是管道、设备或套接字）：不读取它，因为它可能永不结束或永不开始；请先把数据流保存为文件（magbench-cli record）</translation>
    </message>
    <message>
        <source>no file was named to write</source>
        <translation>没有指定要写入的文件</translation>
    </message>
    <message>
        <source>%1 is the input %2: it would be replaced; give another file</source>
        <translation>%1 就是输入文件 %2：它会被覆盖；请换一个文件</translation>
    </message>
    <message>
        <source>%1 is the recording the profile %2 was made from: it would be replaced; give another file</source>
        <translation>%1 是制作校准配置文件 %2 所用的记录：它会被覆盖；请换一个文件</translation>
    </message>
    <message>
        <source>%1 is the calibration history database %2: it would be replaced; give another file</source>
        <translation>%1 是校准历史数据库 %2：它会被覆盖；请换一个文件</translation>
    </message>
    <message>
        <source>%1 is a folder: give a file name</source>
        <translation>%1 是文件夹：请给出文件名</translation>
    </message>
    <message>
        <source>%1 is a database (SQLite): it would be replaced; give another file</source>
        <translation>%1 是数据库（SQLite）：它会被覆盖；请换一个文件</translation>
    </message>
    <message>
        <source>%1 is an existing calibration profile: it is not replaced; give another file, or --force to replace it</source>
        <translation>%1 是已有的校准配置文件：不会覆盖它；请换一个文件，或用 --force 覆盖</translation>
    </message>
</context>
<context>
    <name>paper</name>
    <message>
        <source>parameter &quot;%1&quot; is missing or not a finite number</source>
        <translation>参数“%1”缺失或不是有限数</translation>
    </message>
    <message>
        <source>sensitivities kx, ky, kz must be positive</source>
        <translation>灵敏度 kx、ky、kz 必须为正</translation>
    </message>
    <message>
        <source>total-field error, %1° sweep (nT)</source>
        <translation>总场误差，%1° 扫描（nT）</translation>
    </message>
    <message>
        <source>within %1</source>
        <translation>在 %1 之内</translation>
    </message>
    <message>
        <source>largest shake error, %1° step (nT)</source>
        <translation>最大晃动误差，%1° 步长（nT）</translation>
    </message>
    <message>
        <source>total-field error, dynamic shake (nT)</source>
        <translation>总场误差，动态晃动（nT）</translation>
    </message>
    <message>
        <source>Raw output</source>
        <translation>原始输出</translation>
    </message>
    <message>
        <source>total field, 1° sweep (nT)</source>
        <translation>总场，1° 扫描（nT）</translation>
    </message>
    <message>
        <source>%1 (read off a plot)</source>
        <translation>%1（从图中读取）</translation>
    </message>
    <message>
        <source>total field, dynamic shake 1°–2° (nT)</source>
        <translation>总场，1°–2° 动态晃动（nT）</translation>
    </message>
    <message>
        <source>Corrected with the paper&apos;s rounded Table-1 estimates</source>
        <translation>用论文表 1 中取整的估计参数校正后</translation>
    </message>
    <message>
        <source>Corrected with MagBench&apos;s own estimates</source>
        <translation>用 MagBench 自己的估计参数校正后</translation>
    </message>
</context>
<context>
    <name>parameters</name>
    <message>
        <source>axis angle α: y axis towards z</source>
        <translation>非正交角 α：y 轴偏向 z 轴</translation>
    </message>
    <message>
        <source>axis angle β: x axis out of plane xoz</source>
        <translation>非正交角 β：x 轴偏离 xoz 平面</translation>
    </message>
    <message>
        <source>axis angle γ: x axis out of plane xoy</source>
        <translation>非正交角 γ：x 轴偏离 xoy 平面</translation>
    </message>
    <message>
        <source>field magnitude</source>
        <translation>磁场强度</translation>
    </message>
    <message>
        <source>scale factor, %1 axis</source>
        <translation>灵敏度，%1 轴</translation>
    </message>
    <message>
        <source>offset (hard iron), %1 axis</source>
        <translation>零偏（硬磁），%1 轴</translation>
    </message>
    <message>
        <source>correction matrix, row %1 column %2</source>
        <translation>校正矩阵，第 %1 行第 %2 列</translation>
    </message>
    <message>
        <source>identifiable: yes (rank %1 of %2, largest correlation %3)</source>
        <translation>可辨识：是（秩 %1/%2，最大相关系数 %3）</translation>
    </message>
    <message>
        <source>identifiable: yes (largest correlation %1)</source>
        <translation>可辨识：是（最大相关系数 %1）</translation>
    </message>
    <message>
        <source>identifiable: yes (rank %1 of %2, largest correlation %3), but the orientations covered cannot pin down %4</source>
        <translation>可辨识：是（秩 %1/%2，最大相关系数 %3），但已覆盖的姿态无法确定 %4</translation>
    </message>
    <message>
        <source>identifiable: yes (largest correlation %1), but the orientations covered cannot pin down %2</source>
        <translation>可辨识：是（最大相关系数 %1），但已覆盖的姿态无法确定 %2</translation>
    </message>
    <message>
        <source>%1 parameters (marked in the table)</source>
        <translation>%1 个参数（已在表中标出）</translation>
    </message>
    <message>
        <source>identifiable: barely (rank %1 of %2, largest correlation %3; mind the large σ)</source>
        <translation>可辨识：勉强（秩 %1/%2，最大相关系数 %3；注意 σ 很大）</translation>
    </message>
    <message>
        <source>identifiable: barely (largest correlation %1; mind the large σ)</source>
        <translation>可辨识：勉强（最大相关系数 %1；注意 σ 很大）</translation>
    </message>
    <message>
        <source>identifiable: NO (rank %1 of %2, but with σ too large to mean anything); undetermined: %3</source>
        <translation>可辨识：否（秩 %1/%2，但 σ 大到失去意义）；无法确定：%3</translation>
    </message>
    <message>
        <source>identifiable: NO (but with σ too large to mean anything); undetermined: %1</source>
        <translation>可辨识：否（σ 大到失去意义）；无法确定：%1</translation>
    </message>
    <message>
        <source>identifiable: NO (rank %1 of %2); undetermined: %3</source>
        <translation>可辨识：否（秩 %1/%2）；无法确定：%3</translation>
    </message>
    <message>
        <source>identifiable: NO; undetermined: %1</source>
        <translation>可辨识：否；无法确定：%1</translation>
    </message>
    <message>
        <source>advice: %1</source>
        <translation>建议：%1</translation>
    </message>
</context>
<context>
    <name>profile</name>
    <message>
        <source>the profile records no verdict</source>
        <translation>校准配置文件中没有记录结论</translation>
    </message>
    <message>
        <source>the verdict is FAIL</source>
        <translation>结论为未通过</translation>
    </message>
    <message>
        <source>not a MagBench profile (no &quot;format&quot;: &quot;magbench-profile&quot;)</source>
        <translation>不是 MagBench 校准配置文件（没有 &quot;format&quot;: &quot;magbench-profile&quot;）</translation>
    </message>
    <message>
        <source>&quot;version&quot; must be a whole number</source>
        <translation>&quot;version&quot; 必须是整数</translation>
    </message>
    <message>
        <source>profile version %1 is not supported (this MagBench reads versions 1 to %2)</source>
        <translation>不支持校准配置文件版本 %1（本 MagBench 可读取版本 1 至 %2）</translation>
    </message>
    <message>
        <source>profile version %1 is newer than this MagBench reads (up to version %2): update MagBench to open it</source>
        <translation>校准配置文件版本 %1 比本 MagBench 能读取的更新（最高版本 %2）：请更新 MagBench 后再打开</translation>
    </message>
    <message>
        <source>correction.offset_nT must be three finite numbers</source>
        <translation>correction.offset_nT 必须是三个有限数</translation>
    </message>
    <message>
        <source>correction.matrix must be 3 rows of 3 finite numbers</source>
        <translation>correction.matrix 必须是 3 行、每行 3 个有限数</translation>
    </message>
    <message>
        <source>correction.matrix is singular</source>
        <translation>correction.matrix 是奇异矩阵</translation>
    </message>
    <message>
        <source>correction.matrix is not positive definite (its symmetric part has the eigenvalue %1): a correction never mirrors an axis</source>
        <translation>correction.matrix 不是正定的（其对称部分有特征值 %1）：校正绝不会镜像翻转坐标轴</translation>
    </message>
    <message>
        <source>input_units must be an object {&quot;name&quot;, &quot;nT_per_unit&quot;}</source>
        <translation>input_units 必须是对象 {&quot;name&quot;, &quot;nT_per_unit&quot;}</translation>
    </message>
    <message>
        <source>input_units.name must be text</source>
        <translation>input_units.name 必须是文本</translation>
    </message>
    <message>
        <source>input_units.nT_per_unit must be a number, not text</source>
        <translation>input_units.nT_per_unit 必须是数字，不能是文本</translation>
    </message>
    <message>
        <source>input_units.nT_per_unit must be a number, not that</source>
        <translation>input_units.nT_per_unit 必须是数字，不能是这种值</translation>
    </message>
    <message>
        <source>sensor.id must be text</source>
        <translation>sensor.id 必须是文本</translation>
    </message>
    <message>
        <source>sensor.id holds control characters</source>
        <translation>sensor.id 含有控制字符</translation>
    </message>
    <message>
        <source>&quot;created&quot; must be an ISO 8601 date and time, not &quot;%1&quot;</source>
        <translation>&quot;created&quot; 必须是 ISO 8601 日期时间，而不是“%1”</translation>
    </message>
    <message>
        <source>&quot;model&quot; &quot;%1&quot; is none of offset, scale, paper9, affine12</source>
        <translation>&quot;model&quot; “%1”不是 offset、scale、paper9、affine12 之一</translation>
    </message>
    <message>
        <source>reference_field_nT must be a number</source>
        <translation>reference_field_nT 必须是数字</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be text</source>
        <translation>&quot;%1&quot; 必须是文本</translation>
    </message>
    <message>
        <source>&quot;parameters&quot; must be an object of numbers</source>
        <translation>&quot;parameters&quot; 必须是由数字组成的对象</translation>
    </message>
    <message>
        <source>parameter &quot;%1&quot;: its value and σ must be numbers (σ not negative), or null where undetermined</source>
        <translation>参数“%1”：其值和 σ 必须是数字（σ 不能为负），无法确定时为 null</translation>
    </message>
    <message>
        <source>correction.offset_nT %1 nT is beyond any magnetometer&apos;s range (at most %2 nT)</source>
        <translation>correction.offset_nT %1 nT 超出任何磁强计的量程（最大 %2 nT）</translation>
    </message>
    <message>
        <source>correction.matrix is not finite</source>
        <translation>correction.matrix 不是有限值</translation>
    </message>
    <message>
        <source>correction.matrix scales by %1 … %2, outside %3 … %4: no sensor needs that</source>
        <translation>correction.matrix 的缩放为 %1 … %2，超出 %3 … %4：没有传感器需要这样的校正</translation>
    </message>
    <message>
        <source>input_units.nT_per_unit must be a number from %1 to %2</source>
        <translation>input_units.nT_per_unit 必须是 %1 到 %2 之间的数</translation>
    </message>
    <message>
        <source>parameter &quot;%1&quot; is %2, beyond any magnetometer&apos;s range</source>
        <translation>参数“%1”为 %2，超出任何磁强计的量程</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <source>%1: not JSON (%2 at byte %3)</source>
        <translation>%1：不是 JSON（第 %3 字节处%2）</translation>
    </message>
    <message>
        <source>%1: JSON, but not an object: not a MagBench profile</source>
        <translation>%1：是 JSON，但不是对象：不是 MagBench 校准配置文件</translation>
    </message>
    <message>
        <source>&quot;weighting&quot; must be &quot;equal&quot; or &quot;balanced&quot;</source>
        <translation>&quot;weighting&quot; 必须为 &quot;equal&quot; 或 &quot;balanced&quot;</translation>
    </message>
    <message>
        <source>&quot;recording_sha256&quot; must be 64 hex digits</source>
        <translation>“recording_sha256”必须是 64 位十六进制数字</translation>
    </message>
    <message>
        <source>&quot;recording_bytes&quot; and &quot;recording_samples&quot; must not be negative</source>
        <translation>“recording_bytes”和“recording_samples”不能为负数</translation>
    </message>
    <message>
        <source>&quot;%1&quot; holds control characters</source>
        <translation>“%1”含有控制字符</translation>
    </message>
    <message>
        <source>reference_field_nT must be a number from %1 to %2 nT</source>
        <translation>reference_field_nT 必须是 %1 到 %2 nT 之间的数</translation>
    </message>
    <message>
        <source>%1: %2 MB is not a calibration profile (at most %3 MB)</source>
        <translation>%1：%2 MB 不是校准配置文件（最多 %3 MB）</translation>
    </message>
    <message>
        <source>&quot;as_found&quot; must hold history_id, created, model, residual_rms_nT, reference_nT, threshold_nT, samples and verdict</source>
        <translation>“as_found”必须含有 history_id、created、model、residual_rms_nT、reference_nT、threshold_nT、samples 和 verdict</translation>
    </message>
    <message>
        <source>&quot;as_left&quot; must hold residual_rms_nT, reference_nT, threshold_nT, samples and verdict</source>
        <translation>“as_left”必须含有 residual_rms_nT、reference_nT、threshold_nT、samples 和 verdict</translation>
    </message>
    <message>
        <source>sensor.type must be one of %1</source>
        <translation>sensor.type 必须是 %1 之一</translation>
    </message>
    <message>
        <source>&quot;disposition&quot; must be &quot;rejected&quot; or absent, not &quot;%1&quot;</source>
        <translation>&quot;disposition&quot; 必须为 &quot;rejected&quot; 或省略，而不是“%1”</translation>
    </message>
    <message>
        <source>&quot;profile_id&quot; must be at most 100 letters, digits, -, _, . or :</source>
        <translation>&quot;profile_id&quot; 必须由至多 100 个字母、数字或 -、_、.、: 组成</translation>
    </message>
    <message>
        <source>&quot;vehicle&quot; must be an object</source>
        <translation>&quot;vehicle&quot; 必须是对象</translation>
    </message>
</context>
<context>
    <name>protocols</name>
    <message>
        <source>CSV / Arduino plotter</source>
        <translation>CSV / Arduino 串口绘图器</translation>
    </message>
    <message>
        <source>MotionCal Raw: (Teensy, Adafruit)</source>
        <translation>MotionCal Raw: 格式（Teensy、Adafruit 固件）</translation>
    </message>
    <message>
        <source>NXP Uni:</source>
        <translation>NXP Uni:</translation>
    </message>
    <message>
        <source>HMR2300 ASCII</source>
        <translation>HMR2300 ASCII</translation>
    </message>
    <message>
        <source>HMR2300 binary</source>
        <translation>HMR2300 二进制</translation>
    </message>
    <message>
        <source>MAVLink (ArduPilot, PX4)</source>
        <translation>MAVLink（ArduPilot、PX4 飞控）</translation>
    </message>
</context>
<context>
    <name>recordings</name>
    <message>
        <source>%1, line %2, column %3: %4 is outside any magnetometer&apos;s range (no sensor gives a magnitude above %5 in any unit)</source>
        <translation>%1，第 %2 行，第 %3 列：%4 超出任何磁强计的量程（无论何种单位，都没有传感器给出超过 %5 的模值）</translation>
    </message>
    <message>
        <source>%1: too large to hold in memory</source>
        <translation>%1：太大，内存容纳不下</translation>
    </message>
    <message>
        <source>%1: the header (%2) has no x, y, z columns (names taken: %3)</source>
        <translation>%1：表头（%2）中没有 x、y、z 列（可接受的列名：%3）</translation>
    </message>
    <message>
        <source>%1: %2 columns; x, y, z need three</source>
        <translation>%1：只有 %2 列；x、y、z 需要三列</translation>
    </message>
    <message>
        <source>%1: no reference columns ref_x, ref_y, ref_z (the true field is needed for a reference-vector fit)</source>
        <translation>%1：没有参考列 ref_x、ref_y、ref_z（参考向量拟合需要真实磁场）</translation>
    </message>
    <message>
        <source>%1 has no column &quot;%2&quot; (columns: %3)</source>
        <translation>%1 没有“%2”列（现有列：%3）</translation>
    </message>
    <message>
        <source>none named</source>
        <translation>没有命名的列</translation>
    </message>
    <message>
        <source>x,y,z, mx,my,mz, magx,…, bx,…, b1x,…, fieldx,… (optionally with a unit: x_nT, mx [uT])</source>
        <translation>x,y,z, mx,my,mz, magx,…, bx,…, b1x,…, fieldx,…（可带单位：x_nT, mx [uT]）</translation>
    </message>
</context>
<context>
    <name>reference</name>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>given</source>
        <translation>给定</translation>
    </message>
    <message>
        <source>unknown (scale not absolute)</source>
        <translation>未知（标度非绝对）</translation>
    </message>
    <message>
        <source>the simulated magnetometer&apos;s own field</source>
        <translation>模拟磁强计自身的磁场</translation>
    </message>
    <message>
        <source>WMM2025 at %1: F %2 nT, I %3°, D %4°</source>
        <translation>WMM2025，位置 %1：F %2 nT，I %3°，D %4°</translation>
    </message>
    <message>
        <source>%1 nT is no magnetometer&apos;s field (at most %2 nT, 100 gauss)</source>
        <translation>%1 nT 不是磁强计会测到的磁场（最大 %2 nT，即 100 gauss）</translation>
    </message>
    <message>
        <source>&quot;%1&quot;: give a field in nT, auto, or wmm:LAT,LON,ALT_M,DATE</source>
        <translation>“%1”：请给出以 nT 为单位的磁场、auto 或 wmm:LAT,LON,ALT_M,DATE</translation>
    </message>
    <message>
        <source>given (the simulator&apos;s field)</source>
        <translation>给定（模拟器的磁场）</translation>
    </message>
    <message>
        <source>reference magnetometer, column %1</source>
        <translation>参考磁强计，列 %1</translation>
    </message>
    <message>
        <source>given by the operator (bench settings)</source>
        <translation>由操作员给定（校准台设置）</translation>
    </message>
</context>
<context>
    <name>regions</name>
    <message>
        <source>the field directions around (%1, %2, %3)</source>
        <translation>(%1, %2, %3) 附近的磁场方向</translation>
    </message>
</context>
<context>
    <name>rejects</name>
    <message>
        <source>partial first line</source>
        <translation>首行不完整</translation>
    </message>
    <message>
        <source>wrong line length</source>
        <translation>行长度不对</translation>
    </message>
    <message>
        <source>bad field</source>
        <translation>字段错误</translation>
    </message>
    <message>
        <source>out of range</source>
        <translation>超出范围</translation>
    </message>
    <message>
        <source>not text</source>
        <translation>非文本</translation>
    </message>
    <message>
        <source>bad frame</source>
        <translation>帧错误</translation>
    </message>
    <message>
        <source>line too long</source>
        <translation>行太长</translation>
    </message>
    <message>
        <source>not a number</source>
        <translation>非数字</translation>
    </message>
    <message>
        <source>bad character</source>
        <translation>非法字符</translation>
    </message>
    <message>
        <source>wrong value count</source>
        <translation>数值个数不对</translation>
    </message>
    <message>
        <source>nothing rejected</source>
        <translation>无丢弃</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <extracomment>a count and why: &quot;10 not a number&quot;</extracomment>
        <translation>%2 %1 次</translation>
    </message>
    <message>
        <source>%1 rejected: %2</source>
        <translation>丢弃 %1 次：%2</translation>
    </message>
    <message>
        <source>not finite</source>
        <translation>非有限数</translation>
    </message>
    <message>
        <source>bad CRC</source>
        <translation>CRC 错误</translation>
    </message>
    <message>
        <source>unknown message id</source>
        <translation>未知消息 ID</translation>
    </message>
    <message>
        <source>bytes between frames</source>
        <translation>帧间多余字节</translation>
    </message>
</context>
<context>
    <name>sensortypes</name>
    <message>
        <source>generic gates (no sensor type given: any magnetometer)</source>
        <translation>通用门限（未给出传感器型号：适用于任何磁力计）</translation>
    </message>
    <message>
        <source>largest offset ≤ %1 % of its ±%2 range, the field within it</source>
        <translation>最大零偏 ≤ 其 ±%2 量程的 %1 %，磁场在量程之内</translation>
    </message>
    <message>
        <source>offset gate generic (range not known)</source>
        <translation>零偏门限为通用值（量程未知）</translation>
    </message>
    <message>
        <source>residual rms ≤ %1 (%2 × its noise of %3)</source>
        <translation>残差均方根 ≤ %1（其噪声 %3 的 %2 倍）</translation>
    </message>
    <message>
        <source>residual gate generic (noise not known)</source>
        <translation>残差门限为通用值（噪声未知）</translation>
    </message>
    <message>
        <source>gates of the %1: %2</source>
        <translation>%1 的门限：%2</translation>
    </message>
</context>
<context>
    <name>serial</name>
    <message>
        <source>%1: no such port. Is the device plugged in?</source>
        <translation>%1：没有这个串口。设备插好了吗？</translation>
    </message>
    <message>
        <source>%1: permission denied. Join the serial-port group and log in again: sudo usermod -aG dialout $USER (or the port is in use by another program)</source>
        <translation>%1：权限不足。请加入串口用户组后重新登录：sudo usermod -aG dialout $USER（也可能是串口正被另一个程序占用）</translation>
    </message>
    <message>
        <source>%1: no such port</source>
        <translation>%1：没有这个串口</translation>
    </message>
    <message>
        <source>%1: already open</source>
        <translation>%1：已被打开</translation>
    </message>
    <message>
        <source>%1: cannot be opened (%2)</source>
        <translation>%1：无法打开（%2）</translation>
    </message>
    <message>
        <source>%1: the port refuses these settings (%2)</source>
        <translation>%1：串口不接受这些设置（%2）</translation>
    </message>
    <message>
        <source>%1 open at %2 baud</source>
        <translation>%1 已打开，%2 波特</translation>
    </message>
    <message>
        <source>%1 closed</source>
        <translation>%1 已关闭</translation>
    </message>
    <message>
        <source>%1: data again</source>
        <translation>%1：数据已恢复</translation>
    </message>
    <message>
        <source>%1: no data for %2 s. Check that the device is sending, the cable and the baud rate.</source>
        <translation>%1：%2 s 没有数据。请检查设备是否在发送、线缆以及波特率。</translation>
    </message>
    <message>
        <source>%1 vanished: the cable was pulled or the device reset. Everything received so far is kept.</source>
        <translation>%1 已消失：线缆被拔出或设备已复位。已接收的数据全部保留。</translation>
    </message>
    <message>
        <source>%1: permission denied although MagBench runs as root: another program holds the port, or it is locked</source>
        <translation>%1：权限被拒绝，尽管 MagBench 以 root 身份运行：另一个程序占用了该端口，或端口已被锁定</translation>
    </message>
    <message>
        <source>No port given: pick one from the list.</source>
        <translation>未指定端口：请从列表中选择一个。</translation>
    </message>
    <message>
        <source>%1: a folder, not a port</source>
        <translation>%1：这是文件夹，不是端口</translation>
    </message>
</context>
<context>
    <name>session</name>
    <message>
        <source>This session was not recorded: its samples are not kept.</source>
        <translation>本次会话未被记录：其样本没有保存。</translation>
    </message>
    <message>
        <source>There is no calibration yet: collect until the gates appear.</source>
        <translation>还没有校准：请继续采集，直到出现质量门限。</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <source>%1: holds %2 samples, not the %3 of the calibration</source>
        <translation>%1：包含 %2 个样本，而不是校准所用的 %3 个</translation>
    </message>
    <message>
        <source>The calibration of the recording %1 (%2) is not saved.</source>
        <translation>记录文件 %1 的校准（%2）尚未保存。</translation>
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
        <source>The calibration of this session (%1, %2 samples kept) is not saved.</source>
        <translation>本次会话的校准（%1，保留 %2 个样本）尚未保存。</translation>
    </message>
    <message>
        <source>not finished</source>
        <translation>未完成</translation>
    </message>
    <message>
        <source>The collection of this session (%1 samples kept) has no calibration yet.</source>
        <translation>本次会话的采集（保留 %1 个样本）还没有校准。</translation>
    </message>
    <message>
        <source>It was written into the device on %1, which confirmed it: the device now holds a calibration that no profile and no history has.</source>
        <translation>它已写入 %1 上的设备，设备已确认：设备现在保存着一个没有任何校准配置文件和历史记录的校准。</translation>
    </message>
    <message>
        <source>It was sent to the device on %1 (not confirmed: %2); no profile and no history has it.</source>
        <translation>它已发送到 %1 上的设备（未确认：%2）；没有任何校准配置文件和历史记录保存它。</translation>
    </message>
    <message>
        <source>It was exported for a firmware (%1), but not saved as a profile.</source>
        <translation>它已导出给固件（%1），但没有保存为校准配置文件。</translation>
    </message>
    <message>
        <source>Its raw data was not recorded: discarded, it is gone.</source>
        <translation>它的原始数据没有被记录：丢弃后将不复存在。</translation>
    </message>
    <message>
        <source>Its raw data stays in the session folder (File → Sessions…): %1</source>
        <translation>它的原始数据保留在会话文件夹中（文件 → 会话…）：%1</translation>
    </message>
    <message>
        <source>%1 changed since the profile was saved: its first %2 bytes do not have the checksum the profile names</source>
        <translation>%1 在校准配置文件保存后已被改动：其前 %2 字节的校验和与校准配置文件所记录的不符</translation>
    </message>
</context>
<context>
    <name>sessions</name>
    <message>
        <source>%1: the sessions folder cannot be made</source>
        <translation>%1：无法创建会话文件夹</translation>
    </message>
    <message>
        <source>%1: a session folder cannot be made there</source>
        <translation>%1：无法在那里创建会话文件夹</translation>
    </message>
    <message>
        <source>%1: not a session of the store (no manifest)</source>
        <translation>%1：不是会话库中的会话（没有清单文件）</translation>
    </message>
    <message>
        <source>%1: not a session of the store</source>
        <translation>%1：不是会话库中的会话</translation>
    </message>
    <message>
        <source>%1: cannot be removed</source>
        <translation>%1：无法删除</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <source>%1: shorter than the %2 bytes it had</source>
        <translation>%1：比原有的 %2 字节短</translation>
    </message>
</context>
<context>
    <name>sim</name>
    <message>
        <source>cannot create a pseudo-terminal: %1</source>
        <translation>无法创建伪终端：%1</translation>
    </message>
    <message>
        <source>cannot name the pseudo-terminal: %1</source>
        <translation>无法获取伪终端的名称：%1</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
</context>
<context>
    <name>units</name>
    <message>
        <source>units &quot;%1&quot;: use nT, uT, gauss, counts:NT_PER_COUNT or auto</source>
        <translation>单位“%1”：请使用 nT、uT、gauss、counts:NT_PER_COUNT 或 auto</translation>
    </message>
    <message>
        <source>units &quot;%1&quot;: a count of %2 nT is no magnetometer&apos;s (give %3 to %4 nT per count)</source>
        <translation>单位“%1”：每计数 %2 nT 不是任何磁强计的值（请给出每计数 %3 至 %4 nT）</translation>
    </message>
    <message>
        <source>no samples to guess the units from</source>
        <translation>没有可用来推测单位的样本</translation>
    </message>
    <message>
        <source>cannot guess the units (median magnitude %1): give --units</source>
        <translation>无法推测单位（模值中位数 %1）：请用 --units 指定</translation>
    </message>
    <message>
        <source>units guessed as %1 from the median raw magnitude %2; give --units if that is wrong</source>
        <translation>根据原始模值中位数 %2 推测单位为 %1；若不对，请用 --units 指定</translation>
    </message>
</context>
<context>
    <name>vehicle</name>
    <message>
        <source>the vehicle has no %1</source>
        <translation>飞行器没有 %1</translation>
    </message>
    <message>
        <source>%1 is not a number (%2)</source>
        <translation>%1 不是数字（%2）</translation>
    </message>
    <message>
        <source>the vehicle&apos;s compass matrix is singular</source>
        <translation>飞行器的罗盘矩阵是奇异矩阵</translation>
    </message>
    <message>
        <source>%1, compass %2 (device id not known)</source>
        <translation>%1，罗盘 %2（设备 ID 未知）</translation>
    </message>
    <message>
        <source>%1, compass %2 (device id %3)</source>
        <translation>%1，罗盘 %2（设备 ID %3）</translation>
    </message>
    <message>
        <source>the vehicle&apos;s compass: %1</source>
        <translation>飞行器的罗盘：%1</translation>
    </message>
    <message>
        <source>&quot;autopilot&quot; must be &quot;ardupilot&quot; or &quot;px4&quot;</source>
        <translation>&quot;autopilot&quot; 必须为 &quot;ardupilot&quot; 或 &quot;px4&quot;</translation>
    </message>
    <message>
        <source>&quot;vehicle_type&quot; is not a short text</source>
        <translation>&quot;vehicle_type&quot; 不是简短文本</translation>
    </message>
    <message>
        <source>&quot;vehicle_type&quot; holds a character that is not a letter, digit or space</source>
        <translation>&quot;vehicle_type&quot; 含有字母、数字和空格以外的字符</translation>
    </message>
    <message>
        <source>&quot;compass&quot; must be 1, 2 or 3</source>
        <translation>&quot;compass&quot; 必须是 1、2 或 3</translation>
    </message>
    <message>
        <source>&quot;device_id&quot; must be a whole number from 0 to 4294967295</source>
        <translation>&quot;device_id&quot; 必须是 0 到 4294967295 之间的整数</translation>
    </message>
    <message>
        <source>&quot;system_id&quot; must be a whole number 1…255</source>
        <translation>&quot;system_id&quot; 必须是 1…255 之间的整数</translation>
    </message>
    <message>
        <source>&quot;as_found_parameters&quot; must be an object of at most 32 numbers</source>
        <translation>&quot;as_found_parameters&quot; 必须是由至多 32 个数字组成的对象</translation>
    </message>
    <message>
        <source>&quot;as_found_parameters&quot;: &quot;%1&quot; is not a parameter name with a number</source>
        <translation>&quot;as_found_parameters&quot;：“%1”不是带数值的参数名</translation>
    </message>
    <message>
        <source>%1, line %2: the vehicle note does not read: %3</source>
        <translation>%1，第 %2 行：无法读取飞行器注释行：%3</translation>
    </message>
    <message>
        <source>vehicle</source>
        <translation>飞行器</translation>
    </message>
    <message>
        <source>%1 was not recorded from a flight controller&apos;s compass, so nothing says it belongs to this vehicle&apos;s compass %2. Nothing was sent; record the calibration over MAVLink, or write it as unchecked.</source>
        <translation>%1 不是从飞控的罗盘记录的，因此无从表明它属于此飞行器的罗盘 %2。未发送任何内容；请通过 MAVLink 记录校准，或以不核对的方式写入。</translation>
    </message>
    <message>
        <source>%1 is the calibration of %2, not of compass %3. Nothing was sent.</source>
        <translation>%1 是 %2 的校准，而不是罗盘 %3 的校准。未发送任何内容。</translation>
    </message>
    <message>
        <source>This vehicle&apos;s compass %1 has device id %2, but %3 is the calibration of %4: another sensor&apos;s. Nothing was sent.</source>
        <translation>此飞行器的罗盘 %1 的设备 ID 为 %2，但 %3 是 %4 的校准：属于另一个传感器。未发送任何内容。</translation>
    </message>
    <message>
        <source>The vehicle did not give compass %1&apos;s device id (%2), which PX4 needs to tie a calibration to its sensor. Nothing was sent.</source>
        <translation>飞行器没有给出罗盘 %1 的设备 ID（%2），而 PX4 需要它才能把校准与传感器对应起来。未发送任何内容。</translation>
    </message>
    <message>
        <source>no samples (the compass did not stream)</source>
        <translation>没有样本（罗盘没有输出数据流）</translation>
    </message>
    <message>
        <source>mean %1 nT, rms deviation %2 nT (%3 %) from %4 nT, over %5 samples</source>
        <translation>平均值 %1 nT，相对 %4 nT 的均方根偏差为 %2 nT（%3 %），共 %5 个样本</translation>
    </message>
</context>
<context>
    <name>wmm</name>
    <message>
        <source>%1 &quot;%2&quot; is not a finite number</source>
        <translation>%1“%2”不是有限数</translation>
    </message>
    <message>
        <source>%1: truncated coefficient header at byte %2</source>
        <translation>%1：第 %2 字节处的系数头不完整</translation>
    </message>
    <message>
        <source>%1: corrupt degree and order %2, %3 at byte %4</source>
        <translation>%1：第 %4 字节处的阶数和次数 %2、%3 已损坏</translation>
    </message>
    <message>
        <source>%1: truncated, a degree-%2 set at byte %3 needs %4 bytes</source>
        <translation>%1：文件不完整，第 %3 字节处的 %2 阶系数组需要 %4 字节</translation>
    </message>
    <message>
        <source>World Magnetic Model: no data directory given</source>
        <translation>世界地磁模型（WMM）：没有给出数据目录</translation>
    </message>
    <message>
        <source>World Magnetic Model: %1: no such directory</source>
        <translation>世界地磁模型（WMM）：%1：目录不存在</translation>
    </message>
    <message>
        <source>World Magnetic Model: cannot load %1: %2</source>
        <translation>世界地磁模型（WMM）：无法加载 %1：%2</translation>
    </message>
    <message>
        <source>World Magnetic Model: cannot load %1 from %2: %3</source>
        <translation>世界地磁模型（WMM）：无法从 %2 加载 %1：%3</translation>
    </message>
    <message>
        <source>World Magnetic Model: %1/%2.wmm lacks MinTime, MaxTime, MinHeight or MaxHeight</source>
        <translation>世界地磁模型（WMM）：%1/%2.wmm 缺少 MinTime、MaxTime、MinHeight 或 MaxHeight</translation>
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
        <source>date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>%1 %2 is not a finite number</source>
        <translation>%1 %2 不是有限数</translation>
    </message>
    <message>
        <source>latitude %1 is outside -90 to 90 degrees</source>
        <translation>纬度 %1 超出 -90 至 90 度</translation>
    </message>
    <message>
        <source>date %1 is outside the validity of the World Magnetic Model, %2 to %3</source>
        <translation>日期 %1 超出世界地磁模型（WMM）的有效期 %2 至 %3</translation>
    </message>
    <message>
        <source>altitude %1 m is outside the World Magnetic Model&apos;s range, %2 m to %3 m above the WGS84 ellipsoid</source>
        <translation>高度 %1 m 超出世界地磁模型（WMM）的范围，即 WGS84 椭球面以上 %2 m 至 %3 m</translation>
    </message>
    <message>
        <source>World Magnetic Model: %1</source>
        <translation>世界地磁模型（WMM）：%1</translation>
    </message>
    <message>
        <source>World Magnetic Model: no finite field at %1, %2, %3 m</source>
        <translation>世界地磁模型（WMM）：在 %1、%2、%3 m 处没有有限的磁场值</translation>
    </message>
    <message>
        <source>invalid date</source>
        <translation>无效日期</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not LAT,LON,ALT_M,DATE (4 comma-separated values, DATE as YYYY-MM-DD or a decimal year)</source>
        <translation>“%1”不是 LAT,LON,ALT_M,DATE（4 个用逗号分隔的值，DATE 为 YYYY-MM-DD 或小数年份）</translation>
    </message>
    <message>
        <source>date &quot;%1&quot; is not a calendar date</source>
        <translation>日期“%1”不是有效的日历日期</translation>
    </message>
    <message>
        <source>date &quot;%1&quot; is neither YYYY-MM-DD nor a decimal year</source>
        <translation>日期“%1”既不是 YYYY-MM-DD 也不是小数年份</translation>
    </message>
</context>
</TS>
