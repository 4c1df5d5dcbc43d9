<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <source>Edit Tag List</source>
        <translation>编辑标签列表</translation>
    </message>
</context>
<context>
    <name>hv::studio::AboutReaction</name>
    <message>
        <source>About HandView Studio</source>
        <translation>关于 HandView Studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;HandView Studio %1&lt;/h3&gt;&lt;p&gt;3D hand pose from one depth image with virtual view selection (Cheng et al., AAAI 2022).&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3 · LibTorch %4 · CUDA kernels: %5&lt;/p&gt;</source>
        <translation>&lt;h3&gt;HandView Studio %1&lt;/h3&gt;&lt;p&gt;基于虚拟视角选择、从单幅深度图像估计三维手部姿态（Cheng 等，AAAI 2022）。&lt;/p&gt;&lt;p&gt;Qt %2 · VTK %3 · LibTorch %4 · CUDA 内核：%5&lt;/p&gt;</translation>
    </message>
    <message>
        <source>built</source>
        <translation>已编译</translation>
    </message>
    <message>
        <source>not built</source>
        <translation>未编译</translation>
    </message>
</context>
<context>
    <name>hv::studio::AnalyseAllReaction</name>
    <message>
        <source>Stop analysing (the analysed frames are kept)</source>
        <translation>停止分析（已分析的帧会保留）</translation>
    </message>
    <message>
        <source>Analyse every frame not yet analysed</source>
        <translation>分析所有尚未分析的帧</translation>
    </message>
</context>
<context>
    <name>hv::studio::AnnotationRecoveryBehavior</name>
    <message>
        <source>Annotations of this recording were not saved when the studio last closed. Recover them?</source>
        <translation>上次关闭时此录制的标注未保存。要恢复它们吗？</translation>
    </message>
    <message>
        <source>Recovered unsaved annotations from %1 (not saved yet)</source>
        <translation>已从 %1 恢复未保存的标注（尚未保存）</translation>
    </message>
</context>
<context>
    <name>hv::studio::CameraPresetReaction</name>
    <message>
        <source>Pick a view in the Virtual Views gallery first.</source>
        <translation>请先在虚拟视图库中选择一个视图。</translation>
    </message>
</context>
<context>
    <name>hv::studio::ExportCorrectionsReaction</name>
    <message>
        <source>Export Corrected Joints</source>
        <translation>导出校正后的关节</translation>
    </message>
    <message>
        <source>UVD text (*.txt);;HandView recording (folder)</source>
        <translation>UVD 文本 (*.txt);;HandView 录制（文件夹）</translation>
    </message>
    <message>
        <source>Open a recording first.</source>
        <translation>请先打开一个录制。</translation>
    </message>
    <message>
        <source>Exported %1 corrected frame(s) to %2</source>
        <translation>已将 %1 个校正帧导出到 %2</translation>
    </message>
</context>
<context>
    <name>hv::studio::ExportResultsReaction</name>
    <message>
        <source>Export Results of All Frames</source>
        <translation>导出全部帧的结果</translation>
    </message>
    <message>
        <source>Export Results of This Frame</source>
        <translation>导出当前帧的结果</translation>
    </message>
    <message>
        <source>HandView results (*.json);;CSV (*.csv);;UVD text (*.txt)</source>
        <translation>HandView 结果 (*.json);;CSV (*.csv);;UVD 文本 (*.txt)</translation>
    </message>
    <message>
        <source>Open a recording first.</source>
        <translation>请先打开一个录制。</translation>
    </message>
    <message>
        <source>Exporting results…</source>
        <translation>正在导出结果…</translation>
    </message>
    <message>
        <source>Export cancelled; nothing written.</source>
        <translation>导出已取消；未写入任何内容。</translation>
    </message>
    <message>
        <source>Wrote %1 frame(s) of results to %2</source>
        <translation>已将 %1 帧结果写入 %2</translation>
    </message>
</context>
<context>
    <name>hv::studio::ExportScreenshotReaction</name>
    <message>
        <source>Whole window</source>
        <translation>整个窗口</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <source>Export Screenshot</source>
        <translation>导出截图</translation>
    </message>
    <message>
        <source>Capture:</source>
        <translation>截取：</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>%1: cannot write the screenshot</source>
        <translation>%1：无法写入截图</translation>
    </message>
    <message>
        <source>Saved the screenshot (%1 × %2 pixels) to %3</source>
        <translation>截图已保存（%1 × %2 像素）：%3</translation>
    </message>
</context>
<context>
    <name>hv::studio::ExportVideoReaction</name>
    <message>
        <source>Export Video</source>
        <translation>导出视频</translation>
    </message>
    <message>
        <source>AVI, Motion JPEG (*.avi);;MPEG-4 (*.mp4)</source>
        <translation>AVI，Motion JPEG (*.avi);;MPEG-4 (*.mp4)</translation>
    </message>
    <message>
        <source>A video is being exported already.</source>
        <translation>已有视频正在导出。</translation>
    </message>
    <message>
        <source>Open a recording first.</source>
        <translation>请先打开一个录制。</translation>
    </message>
    <message>
        <source>Exporting video…</source>
        <translation>正在导出视频…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Video export cancelled; nothing written.</source>
        <translation>视频导出已取消；未写入任何内容。</translation>
    </message>
    <message>
        <source>Frame %1 cannot be read: the video stops.</source>
        <translation>无法读取第 %1 帧：视频导出停止。</translation>
    </message>
    <message>
        <source>Wrote %1 frames of video to %2</source>
        <translation>已将 %1 帧视频写入 %2</translation>
    </message>
</context>
<context>
    <name>hv::studio::ImportComparisonReaction</name>
    <message>
        <source>Import Results for Comparison</source>
        <translation>导入结果以作比较</translation>
    </message>
    <message>
        <source>UVD text (*.txt);;All files (*)</source>
        <translation>UVD 文本 (*.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Open a recording first.</source>
        <translation>请先打开一个录制。</translation>
    </message>
    <message>
        <source>Scoring %1…</source>
        <translation>正在评分 %1…</translation>
    </message>
    <message>
        <source>Imported %1: mean error %2 mm over %3 frames</source>
        <translation>已导入 %1：%3 帧的平均误差 %2 mm</translation>
    </message>
</context>
<context>
    <name>hv::studio::LanguageMenuReaction</name>
    <message>
        <source>The language changes when HandView Studio is started again.</source>
        <translation>重新启动 HandView Studio 后语言才会更改。</translation>
    </message>
    <message>
        <source>&amp;System Default</source>
        <translation>系统默认(&amp;S)</translation>
    </message>
</context>
<context>
    <name>hv::studio::LocatorReaction</name>
    <message>
        <source>&amp;Ground Truth Where Labelled</source>
        <translation>有标注时用真值(&amp;G)</translation>
    </message>
    <message>
        <source>The official rule: the crop centred on the labelled joints; frames without labels are found automatically</source>
        <translation>官方规则:裁剪以标注关节为中心;无标注的帧自动寻找</translation>
    </message>
    <message>
        <source>&amp;Automatic (No Labels)</source>
        <translation>自动(无需标注)(&amp;A)</translation>
    </message>
    <message>
        <source>The hand found from depth alone and followed from frame to frame, as on a recording of your own; click the hand in the scene to put it right</source>
        <translation>仅凭深度找到手并逐帧跟踪,与您自己的录制相同;在场景中点击手可纠正</translation>
    </message>
    <message>
        <source>Centres from a &amp;File…</source>
        <translation>从文件读取中心(&amp;F)…</translation>
    </message>
    <message>
        <source>A centre per frame, one line each (x y z in mm, or invalid), as V2V-PoseNet published them</source>
        <translation>每帧一个中心,每行一个(x y z,单位 mm,或 invalid),与 V2V-PoseNet 发布的格式相同</translation>
    </message>
    <message>
        <source>Hand Centres</source>
        <translation>手部中心</translation>
    </message>
    <message>
        <source>Centre files (*.txt);;All files (*)</source>
        <translation>中心文件 (*.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Crops centred by: %1</source>
        <translation>裁剪中心来源:%1</translation>
    </message>
    <message>
        <source>Centres from a &amp;File (%1)…</source>
        <translation>从文件读取中心(%1)(&amp;F)…</translation>
    </message>
</context>
<context>
    <name>hv::studio::LookThroughViewReaction</name>
    <message>
        <source>The frame has no virtual cameras until it is analysed.</source>
        <translation>本帧分析完成之前没有虚拟相机。</translation>
    </message>
    <message>
        <source>Look Through View</source>
        <translation>从视图观察</translation>
    </message>
    <message>
        <source>Virtual camera (0–24):</source>
        <translation>虚拟相机（0–24）：</translation>
    </message>
</context>
<context>
    <name>hv::studio::MainWindow</name>
    <message>
        <source>HandView Studio[*]</source>
        <translation>HandView Studio[*]</translation>
    </message>
    <message>
        <source>&lt;h2&gt;HandView Studio&lt;/h2&gt;&lt;p&gt;Open a recording or a depth image (File › Open…).&lt;/p&gt;&lt;p style='color:gray'&gt;HandView recordings, folders of 16-bit depth PNGs (mm) or single PNGs.&lt;br&gt;The demo recording: resources/demo.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;HandView Studio&lt;/h2&gt;&lt;p&gt;打开一个录制或一幅深度图像（文件 › 打开…）。&lt;/p&gt;&lt;p style='color:gray'&gt;HandView 录制、16 位深度 PNG（毫米）文件夹或单个 PNG。&lt;br&gt;演示录制：resources/demo。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Pipeline (Teaching Mode)</source>
        <translation>流程（教学模式）</translation>
    </message>
    <message>
        <source>&amp;Teaching Mode</source>
        <translation>教学模式(&amp;T)</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>Device: CUDA</source>
        <translation>设备：CUDA</translation>
    </message>
    <message>
        <source>Device: CPU</source>
        <translation>设备：CPU</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <source>Analysing frame %1…</source>
        <translation>正在分析第 %1 帧…</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>时间轴</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <source>Analyse All</source>
        <translation>全部分析</translation>
    </message>
    <message>
        <source>Next Worst</source>
        <translation>下一个最差</translation>
    </message>
    <message>
        <source>Ctrl+W</source>
        <translation>Ctrl+W</translation>
    </message>
    <message>
        <source>Next Match</source>
        <translation>下一个匹配</translation>
    </message>
    <message>
        <source>Ctrl+J</source>
        <translation>Ctrl+J</translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Annotation</source>
        <translation>标注</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;Folder…</source>
        <translation>打开文件夹(&amp;F)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>Open &amp;Model…</source>
        <translation>打开模型(&amp;M)…</translation>
    </message>
    <message>
        <source>Export Results of This &amp;Frame…</source>
        <translation>导出当前帧的结果(&amp;F)…</translation>
    </message>
    <message>
        <source>Export Results of &amp;All Frames…</source>
        <translation>导出全部帧的结果(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Import Results for Comparison…</source>
        <translation>导入结果以作比较(&amp;I)…</translation>
    </message>
    <message>
        <source>Save &amp;Annotations</source>
        <translation>保存标注(&amp;A)</translation>
    </message>
    <message>
        <source>Export &amp;Corrected Joints…</source>
        <translation>导出校正后的关节(&amp;C)…</translation>
    </message>
    <message>
        <source>Export &amp;Screenshot…</source>
        <translation>导出截图(&amp;S)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>Export &amp;Video…</source>
        <translation>导出视频(&amp;V)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>&amp;Original Camera</source>
        <translation>原始相机(&amp;O)</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>Look &amp;Through Picked View</source>
        <translation>通过所选视图观察(&amp;T)</translation>
    </message>
    <message>
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <source>Click a view in the gallery first</source>
        <translation>请先在视图库中点击一个视图</translation>
    </message>
    <message>
        <source>&amp;Skeletons</source>
        <translation>骨架(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Ground Truth</source>
        <translation>真值(&amp;G)</translation>
    </message>
    <message>
        <source>&amp;Fused Estimate</source>
        <translation>融合估计(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Picked View's Estimate</source>
        <translation>所选视图的估计(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Corrected Joints</source>
        <translation>校正后的关节(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>下一帧(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Previous Frame</source>
        <translation>上一帧(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About HandView Studio</source>
        <translation>关于 HandView Studio(&amp;A)</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>选择</translation>
    </message>
    <message>
        <source>Virtual Views</source>
        <translation>虚拟视图</translation>
    </message>
    <message>
        <source>Device: %1 · analysis %2 ms</source>
        <translation>设备：%1 · 分析 %2 ms</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Presenter Mode</source>
        <translation>演示模式(&amp;P)</translation>
    </message>
    <message>
        <source>%1, frame %2 of %3[*] — HandView Studio</source>
        <translation>%1，第 %2 帧 / 共 %3 帧[*] — HandView Studio</translation>
    </message>
    <message>
        <source>Open &amp;Results…</source>
        <translation>打开结果(&amp;R)…</translation>
    </message>
    <message>
        <source>Compare with R&amp;un…</source>
        <translation>与另一次运行比较(&amp;U)…</translation>
    </message>
    <message>
        <source>&amp;Rig Overview (Reset Camera)</source>
        <translation>相机阵列总览（重置视角）(&amp;R)</translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>&amp;Side View</source>
        <translation>侧视图(&amp;S)</translation>
    </message>
    <message>
        <source>Ctrl+2</source>
        <translation>Ctrl+2</translation>
    </message>
    <message>
        <source>To&amp;p View</source>
        <translation>俯视图(&amp;P)</translation>
    </message>
    <message>
        <source>Ctrl+3</source>
        <translation>Ctrl+3</translation>
    </message>
    <message>
        <source>Look Through &amp;View…</source>
        <translation>从视图观察(&amp;V)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <source>&amp;Hide Points Outside the Crop</source>
        <translation>隐藏裁剪框外的点(&amp;H)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>Ctrl+/</source>
        <translation>Ctrl+/</translation>
    </message>
    <message>
        <source>Next Biggest &amp;Disagreement</source>
        <translation>下一个最大分歧(&amp;D)</translation>
    </message>
    <message>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>分析(&amp;A)</translation>
    </message>
    <message>
        <source>Hand &amp;Locator</source>
        <translation>手部定位(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Click the Hand in the 3D View</source>
        <translation>在三维视图中点击手(&amp;C)</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Centre this frame's crop on the hand where you click; the frames after follow it</source>
        <translation>将本帧的裁剪中心放在您点击的手上;之后的帧随之跟踪</translation>
    </message>
    <message>
        <source>&amp;Second Run's Estimate</source>
        <translation>第二次运行的估计(&amp;S)</translation>
    </message>
    <message>
        <source>Device: %1 · analysis read from file</source>
        <translation>设备：%1 · 分析读自文件</translation>
    </message>
</context>
<context>
    <name>hv::studio::NextDisagreementReaction</name>
    <message>
        <source>Open a second run (File › Compare with Run…) with frames in common first.</source>
        <translation>请先打开与本录制有共同帧的另一次运行（文件 › 与另一次运行比较…）。</translation>
    </message>
</context>
<context>
    <name>hv::studio::NextMatchReaction</name>
    <message>
        <source>No frame matches “%1”.</source>
        <translation>没有帧匹配“%1”。</translation>
    </message>
</context>
<context>
    <name>hv::studio::NextWorstReaction</name>
    <message>
        <source>Analyse All first: the worst frames need every frame's error.</source>
        <translation>请先“全部分析”：找出最差的帧需要每一帧的误差。</translation>
    </message>
</context>
<context>
    <name>hv::studio::OpenModelReaction</name>
    <message>
        <source>Open Model Bundle</source>
        <translation>打开模型包</translation>
    </message>
</context>
<context>
    <name>hv::studio::OpenRecordingReaction</name>
    <message>
        <source>Open Recording Folder</source>
        <translation>打开录制文件夹</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <source>Open Recording File</source>
        <translation>打开录制文件</translation>
    </message>
    <message>
        <source>Recordings and depth images (*.bag *.mkv *.png);;RealSense recordings (*.bag);;Azure Kinect recordings (*.mkv);;Depth images (*.png);;All files (*)</source>
        <translation>录制与深度图像 (*.bag *.mkv *.png);;RealSense 录制 (*.bag);;Azure Kinect 录制 (*.mkv);;深度图像 (*.png);;所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>hv::studio::OpenResultsReaction</name>
    <message>
        <source>Open Results</source>
        <translation>打开结果</translation>
    </message>
    <message>
        <source>Compare with Run</source>
        <translation>与另一次运行比较</translation>
    </message>
    <message>
        <source>HandView results (*.h5 *.json);;All files (*)</source>
        <translation>HandView 结果 (*.h5 *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>%1 frames known; numbers from %2</source>
        <translation>已知 %1 帧；数据来自 %2</translation>
    </message>
    <message>
        <source>Comparing with %1: the timeline shows how far the runs are apart</source>
        <translation>正在与 %1 比较：时间轴显示两次运行相差多远</translation>
    </message>
</context>
<context>
    <name>hv::studio::PlaybackBehavior</name>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>starting…</source>
        <translation>正在开始…</translation>
    </message>
    <message>
        <source>analysing frame %1…</source>
        <translation>正在分析第 %1 帧…</translation>
    </message>
    <message>
        <source>analysing as it plays, %1 fps</source>
        <translation>边播放边分析，%1 帧/秒</translation>
    </message>
    <message>
        <source>playing %1 fps</source>
        <translation>正在播放 %1 帧/秒</translation>
    </message>
    <message>
        <source>Frames not analysed yet are analysed as playback reaches them; none is skipped.</source>
        <translation>尚未分析的帧在播放到时进行分析；不会跳过任何帧。</translation>
    </message>
    <message>
        <source>Every frame is shown with its kept analysis.</source>
        <translation>每一帧都以其保存的分析结果显示。</translation>
    </message>
</context>
<context>
    <name>hv::studio::RecentFilesReaction</name>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
</context>
<context>
    <name>hv::studio::ReseedHandReaction</name>
    <message>
        <source>Click the hand in the 3D view (Esc: cancel)</source>
        <translation>在三维视图中点击手(Esc:取消)</translation>
    </message>
    <message>
        <source>No point there: click on the hand's points</source>
        <translation>那里没有点:请点击手上的点</translation>
    </message>
    <message>
        <source>Frame %1 is centred on the hand where you clicked (pixel %2, %3); the frames after it follow from there</source>
        <translation>第 %1 帧已以您点击的手为中心(像素 %2, %3);之后的帧从这里开始跟踪</translation>
    </message>
</context>
<context>
    <name>hv::studio::SaveAnnotationsReaction</name>
    <message>
        <source>Open a recording first.</source>
        <translation>请先打开一个录制。</translation>
    </message>
    <message>
        <source>%1 changed on disk since it was read. Overwrite it with these annotations?</source>
        <translation>%1 在读取后已被修改。要用当前标注覆盖它吗？</translation>
    </message>
    <message>
        <source>%1 changed on disk: not overwritten. Your edits are kept (and autosaved).</source>
        <translation>%1 已在磁盘上被修改：未覆盖。您的编辑仍保留（并已自动保存）。</translation>
    </message>
    <message>
        <source>Saved annotations to %1</source>
        <translation>标注已保存到 %1</translation>
    </message>
</context>
<context>
    <name>hv::studio::ShortcutsReaction</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>按键</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>操作</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>位置</translation>
    </message>
</context>
<context>
    <name>hv::studio::StatusReporter</name>
    <message>
        <source>HandView Studio</source>
        <translation>HandView Studio</translation>
    </message>
</context>
<context>
    <name>hv::studio::UnsavedChangesBehavior</name>
    <message>
        <source>HandView Studio</source>
        <translation>HandView Studio</translation>
    </message>
    <message>
        <source>Save the changed annotations?</source>
        <translation>保存已更改的标注吗？</translation>
    </message>
</context>
<context>
    <name>hv::studio::UserGuideReaction</name>
    <message>
        <source>HandView Studio User Guide</source>
        <translation>HandView Studio 用户指南</translation>
    </message>
</context>
<context>
    <name>hv::widgets::AnalysisCache</name>
    <message>
        <source>The analysis cache %1 is of another version of this recording: it is not used, and is written anew as frames are analysed.</source>
        <translation>分析缓存 %1 属于此录制的另一个版本：不予使用，并会在分析各帧时重新写入。</translation>
    </message>
    <message>
        <source>The analysis cache could not be read (%1): it is not used, and is written anew as frames are analysed. The annotations are not affected.</source>
        <translation>无法读取分析缓存（%1）：不予使用，并会在分析各帧时重新写入。标注不受影响。</translation>
    </message>
</context>
<context>
    <name>hv::widgets::AnnotationDocument</name>
    <message>
        <source>%1 is read-only: annotations are kept in %2</source>
        <translation>%1 为只读：标注保存在 %2</translation>
    </message>
    <message>
        <source>Recover Unsaved Annotations</source>
        <translation>恢复未保存的标注</translation>
    </message>
</context>
<context>
    <name>hv::widgets::AnnotationPanel</name>
    <message>
        <source>Flag this frame</source>
        <translation>标记此帧</translation>
    </message>
    <message>
        <source>New tag…</source>
        <translation>新标签…</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <source>Note on this frame</source>
        <translation>此帧的备注</translation>
    </message>
    <message>
        <source>Joint correction</source>
        <translation>关节校正</translation>
    </message>
    <message>
        <source>From Fused</source>
        <translation>从融合估计</translation>
    </message>
    <message>
        <source>From Truth</source>
        <translation>从真值</translation>
    </message>
    <message>
        <source>From Previous</source>
        <translation>从上一帧</translation>
    </message>
    <message>
        <source>Copy the corrected joints of the previous frame</source>
        <translation>复制上一帧校正后的关节</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <source>keeps its depth in that view</source>
        <translation>保持其在该视图中的深度</translation>
    </message>
    <message>
        <source>snaps to the nearest surface</source>
        <translation>吸附到最近的表面</translation>
    </message>
    <message>
        <source>A dragged joint</source>
        <translation>拖动的关节</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>Visible</source>
        <translation>可见</translation>
    </message>
    <message>
        <source>Place Selected Joint in Two Views</source>
        <translation>在两个视图中放置所选关节</translation>
    </message>
    <message>
        <source>Click the joint in one virtual view, then in another: it goes where the two rays meet</source>
        <translation>在一个虚拟视图中点击关节，再在另一个中点击：关节将放在两条射线相交处</translation>
    </message>
    <message>
        <source>Flag Frame</source>
        <translation>标记帧</translation>
    </message>
    <message>
        <source>Unflag Frame</source>
        <translation>取消标记帧</translation>
    </message>
    <message>
        <source>Tag “%1”</source>
        <translation>标签“%1”</translation>
    </message>
    <message>
        <source>Edit Note</source>
        <translation>编辑备注</translation>
    </message>
    <message>
        <source>Clear Corrected Joints</source>
        <translation>清除校正的关节</translation>
    </message>
    <message>
        <source>Joint Visibility</source>
        <translation>关节可见性</translation>
    </message>
    <message>
        <source>%1–%2 %3 mm (%4)</source>
        <translation>%1–%2 %3 mm（%4）</translation>
    </message>
    <message>
        <source>this frame's ground truth</source>
        <translation>此帧的真值</translation>
    </message>
    <message>
        <source>a typical adult hand</source>
        <translation>典型成人手</translation>
    </message>
    <message>
        <source>&lt;b&gt;Bone lengths off by more than 25 %&lt;/b&gt; from %1: %2</source>
        <translation>&lt;b&gt;骨长与%1相差超过 25%&lt;/b&gt;：%2</translation>
    </message>
    <message>
        <source>occlusion</source>
        <translation>遮挡</translation>
    </message>
    <message>
        <source>missing depth</source>
        <translation>深度缺失</translation>
    </message>
    <message>
        <source>wrong crop</source>
        <translation>裁剪错误</translation>
    </message>
    <message>
        <source>self-contact</source>
        <translation>自接触</translation>
    </message>
    <message>
        <source>sensor noise</source>
        <translation>传感器噪声</translation>
    </message>
    <message>
        <source>bad label</source>
        <translation>标签错误</translation>
    </message>
    <message>
        <source>object in hand</source>
        <translation>手中有物体</translation>
    </message>
</context>
<context>
    <name>hv::widgets::BackgroundTask</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>hv::widgets::ConfidenceColorMap</name>
    <message>
        <source>view confidence</source>
        <translation>视角置信度</translation>
    </message>
    <message>
        <source>low</source>
        <translation>低</translation>
    </message>
    <message>
        <source>high</source>
        <translation>高</translation>
    </message>
</context>
<context>
    <name>hv::widgets::FrameFilterBox</name>
    <message>
        <source>Which frames the magenta ticks mark and Next Match visits</source>
        <translation>品红色刻度标记、“下一个匹配”访问的帧</translation>
    </message>
    <message>
        <source>All frames</source>
        <translation>全部帧</translation>
    </message>
    <message>
        <source>Annotated</source>
        <translation>已标注</translation>
    </message>
    <message>
        <source>Flagged</source>
        <translation>已标记</translation>
    </message>
    <message>
        <source>Corrected</source>
        <translation>已校正</translation>
    </message>
    <message>
        <source>Tag: %1</source>
        <translation>标签：%1</translation>
    </message>
</context>
<context>
    <name>hv::widgets::FrameInfoPanel</name>
    <message>
        <source>No recording open.</source>
        <translation>未打开录制。</translation>
    </message>
    <message>
        <source>hand at u %1, v %2, %3 mm</source>
        <translation>手位于 u %1，v %2，%3 mm</translation>
    </message>
    <message>
        <source>locating the hand…</source>
        <translation>正在定位手部…</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>crop centred on the ground truth</source>
        <translation>裁剪以真值为中心</translation>
    </message>
    <message>
        <source>crop centred on the hand where you clicked</source>
        <translation>裁剪以您点击的手为中心</translation>
    </message>
    <message>
        <source>crop centred by the centre file %1</source>
        <translation>裁剪中心来自中心文件 %1</translation>
    </message>
    <message>
        <source>crop centred automatically (from depth, refined by the model)</source>
        <translation>裁剪中心自动确定(由深度得出,经模型细化)</translation>
    </message>
    <message>
        <source>crop centred automatically (from depth)</source>
        <translation>裁剪中心自动确定(由深度得出)</translation>
    </message>
    <message>
        <source>, %1 mm from the ground truth's centre</source>
        <translation>,距真值中心 %1 mm</translation>
    </message>
    <message>
        <source>PgUp, PgDn: the previous, the next frame</source>
        <translation>PgUp、PgDn：上一帧、下一帧</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;frame %2 of %3&lt;br&gt;%4</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;第 %2 帧 / 共 %3 帧&lt;br&gt;%4</translation>
    </message>
    <message>
        <source>%1 × %2 pixels&lt;br&gt;camera fx %3, fy %4&lt;br&gt;%5 points</source>
        <translation>%1 × %2 像素&lt;br&gt;相机 fx %3，fy %4&lt;br&gt;%5 个点</translation>
    </message>
</context>
<context>
    <name>hv::widgets::FrameSpinBox</name>
    <message>
        <source>frame </source>
        <translation>帧 </translation>
    </message>
</context>
<context>
    <name>hv::widgets::JointCorrectionTool</name>
    <message>
        <source>Click the selected joint in one virtual view, then in another.</source>
        <translation>在一个虚拟视图中点击所选关节，然后在另一个视图中点击。</translation>
    </message>
    <message>
        <source>Frame %1 has no estimate yet to start from.</source>
        <translation>第 %1 帧还没有可作为起点的估计。</translation>
    </message>
    <message>
        <source>Frame %1 has no ground truth in the %2 layout.</source>
        <translation>第 %1 帧没有 %2 布局的真值。</translation>
    </message>
    <message>
        <source>The previous frame has no corrected joints to copy.</source>
        <translation>上一帧没有可复制的校正关节。</translation>
    </message>
    <message>
        <source>Start Correction from %1</source>
        <translation>从 %1 开始校正</translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation>移动 %1</translation>
    </message>
    <message>
        <source>Select the joint to place in the table first.</source>
        <translation>请先在表格中选择要放置的关节。</translation>
    </message>
    <message>
        <source>View %1 picked. Now click the same joint in another view.</source>
        <translation>已选视图 %1。现在在另一个视图中点击同一关节。</translation>
    </message>
    <message>
        <source>Place %1 from Views %2 and %3</source>
        <translation>由视图 %2 和 %3 放置 %1</translation>
    </message>
    <message>
        <source>Placed %1 where the rays of views %2 and %3 meet (%4 mm apart).</source>
        <translation>已将 %1 放在视图 %2 和 %3 的射线相交处（相距 %4 mm）。</translation>
    </message>
</context>
<context>
    <name>hv::widgets::JointNames</name>
    <message>
        <source>wrist</source>
        <translation>手腕</translation>
    </message>
    <message>
        <source>palm</source>
        <translation>手掌</translation>
    </message>
    <message>
        <source>back</source>
        <translation>背侧</translation>
    </message>
    <message>
        <source>thumb</source>
        <translation>拇指</translation>
    </message>
    <message>
        <source>index</source>
        <translation>食指</translation>
    </message>
    <message>
        <source>middle</source>
        <translation>中指</translation>
    </message>
    <message>
        <source>ring</source>
        <translation>无名指</translation>
    </message>
    <message>
        <source>little</source>
        <translation>小指</translation>
    </message>
    <message>
        <source>tip</source>
        <translation>指尖</translation>
    </message>
    <message>
        <source>mid</source>
        <translation>中节</translation>
    </message>
    <message>
        <source>root</source>
        <translation>根部</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <extracomment>Two words of a joint's name, e.g. "thumb" and "tip"; Chinese joins them without a space.</extracomment>
        <translation>%1%2</translation>
    </message>
</context>
<context>
    <name>hv::widgets::KeptViews</name>
    <message>
        <source>%1 (%2%)</source>
        <translation>%1（%2%）</translation>
    </message>
    <message numerus="yes">
        <source>%1 and %n more</source>
        <translation>
            <numerusform>%1 及其他 %n 个</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hv::widgets::MetricsWidget</name>
    <message>
        <source>Not analysed yet (Analyse All)</source>
        <translation>尚未分析（全部分析）</translation>
    </message>
    <message>
        <source>Analyse the recording (Timeline › Analyse All) to see per-joint errors and the success curve.</source>
        <translation>分析录制（时间轴 › 全部分析）以查看各关节误差和成功率曲线。</translation>
    </message>
    <message>
        <source>Error per joint</source>
        <translation>各关节误差</translation>
    </message>
    <message>
        <source>Success curve</source>
        <translation>成功率曲线</translation>
    </message>
    <message>
        <source>mean error (mm)</source>
        <translation>平均误差 (mm)</translation>
    </message>
    <message>
        <source>error threshold (mm)</source>
        <translation>误差阈值 (mm)</translation>
    </message>
    <message>
        <source>frames with every joint within it (%)</source>
        <translation>所有关节都在阈值内的帧 (%)</translation>
    </message>
    <message>
        <source>HandView %1</source>
        <translation>HandView %1</translation>
    </message>
    <message>
        <source>%1 over %2 frames: mean %3 mm</source>
        <translation>%1，共 %2 帧：平均 %3 mm</translation>
    </message>
    <message>
        <source>%1: mean %2 mm</source>
        <translation>%1：平均 %2 mm</translation>
    </message>
    <message>
        <source>%i
%l: %y mm</source>
        <translation>%i
%l：%y mm</translation>
    </message>
    <message>
        <source>%l
%y % of frames within %x mm</source>
        <translation>%l
%y % 的帧在 %x mm 以内</translation>
    </message>
    <message>
        <source>%1 over 1 frame: mean %2 mm</source>
        <translation>%1，共 1 帧：平均 %2 mm</translation>
    </message>
</context>
<context>
    <name>hv::widgets::PipelineStrip</name>
    <message>
        <source>Depth</source>
        <translation>深度图</translation>
    </message>
    <message>
        <source>Crop</source>
        <translation>裁剪</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>点云</translation>
    </message>
    <message>
        <source>Virtual cameras</source>
        <translation>虚拟相机</translation>
    </message>
    <message>
        <source>Rendered views</source>
        <translation>渲染视图</translation>
    </message>
    <message>
        <source>Per-view poses</source>
        <translation>各视图姿态</translation>
    </message>
    <message>
        <source>Confidences</source>
        <translation>置信度</translation>
    </message>
    <message>
        <source>Top-N</source>
        <translation>前 N 个视图</translation>
    </message>
    <message>
        <source>Fused pose</source>
        <translation>融合姿态</translation>
    </message>
    <message>
        <source>The sensor's depth image: every pixel is a distance in millimetres (dark: no measurement).</source>
        <translation>传感器的深度图像：每个像素是以毫米计的距离（暗色：无测量）。</translation>
    </message>
    <message>
        <source>A cube around the hand centre is cut out and resized to 176 × 176 pixels: the only input the rest sees.</source>
        <translation>以手部中心为中心裁出一个立方体并缩放到 176 × 176 像素：这是后续各步唯一的输入。</translation>
    </message>
    <message>
        <source>The crop's pixels become 3D points in the camera's space (shown in the scene).</source>
        <translation>裁剪图的像素变为相机坐标系中的三维点（显示在场景中）。</translation>
    </message>
    <message>
        <source>25 virtual cameras on a sphere around the hand, ±60° in elevation and azimuth, look at it from other sides.</source>
        <translation>手周围球面上的 25 个虚拟相机（仰角和方位角 ±60°）从其他方向观察它。</translation>
    </message>
    <message>
        <source>The points are re-rendered from each virtual camera with a z-buffer: 25 new depth images (the gallery).</source>
        <translation>用 z 缓冲从每个虚拟相机重新渲染这些点：得到 25 幅新的深度图像（视图库）。</translation>
    </message>
    <message>
        <source>The A2J network estimates the 3D joints in every view; each view's joints are rotated back to the camera.</source>
        <translation>A2J 网络在每个视图中估计三维关节；各视图的关节再旋转回原始相机。</translation>
    </message>
    <message>
        <source>A confidence network scores the views: the teacher from all 25 views' features, the light student from the crop alone.</source>
        <translation>置信度网络为各视图打分：教师网络依据全部 25 个视图的特征，轻量学生网络仅依据裁剪图。</translation>
    </message>
    <message>
        <source>The N most confident views are kept; their softmax weights decide how much each counts.</source>
        <translation>保留置信度最高的 N 个视图；它们的 softmax 权重决定各自所占比重。</translation>
    </message>
    <message>
        <source>The kept views' joints are averaged with those weights into one 3D pose.</source>
        <translation>保留视图的关节按这些权重平均为一个三维姿态。</translation>
    </message>
    <message>
        <source>%1 × %2 pixels, %3–%4 mm</source>
        <translation>%1 × %2 像素，%3–%4 mm</translation>
    </message>
    <message>
        <source>centre at pixel (%1, %2), %3 mm away; cube %4 mm; %5 hand pixels</source>
        <translation>中心位于像素 (%1, %2)，距离 %3 mm；立方体 %4 mm；%5 个手部像素</translation>
    </message>
    <message>
        <source>views 0…24 (gold: kept)</source>
        <translation>视图 0…24（金色：保留）</translation>
    </message>
    <message>
        <source>highest: view %1 with %2%</source>
        <translation>最高：视图 %1，%2%</translation>
    </message>
    <message>
        <source>kept: %1</source>
        <translation>保留：%1</translation>
    </message>
    <message>
        <source>%1 joints from views %2 (the thick skeleton in the scene)</source>
        <translation>来自视图 %2 的 %1 个关节（场景中的粗骨架）</translation>
    </message>
    <message>
        <source>(the frame is not analysed yet)</source>
        <translation>（该帧尚未分析）</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; · %2&lt;br&gt;&lt;span style='color:gray'&gt;%3&lt;/span&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; · %2&lt;br&gt;&lt;span style='color:gray'&gt;%3&lt;/span&gt;</translation>
    </message>
</context>
<context>
    <name>hv::widgets::RecordingSweep</name>
    <message>
        <source>Analysing every frame…</source>
        <translation>正在分析所有帧…</translation>
    </message>
</context>
<context>
    <name>hv::widgets::SceneView</name>
    <message>
        <source>Looking through the original camera</source>
        <translation>正在通过原始相机观察</translation>
    </message>
    <message>
        <source>Looking through virtual camera %1</source>
        <translation>正在通过虚拟相机 %1 观察</translation>
    </message>
    <message>
        <source>&lt;b&gt;View %1&lt;/b&gt;: elevation %2°, azimuth %3°</source>
        <translation>&lt;b&gt;视图 %1&lt;/b&gt;：仰角 %2°，方位角 %3°</translation>
    </message>
    <message>
        <source>&lt;br&gt;confidence %1%</source>
        <translation>&lt;br&gt;置信度 %1%</translation>
    </message>
    <message>
        <source>, error %1 mm</source>
        <translation>，误差 %1 mm</translation>
    </message>
    <message>
        <source>%1 · %2%</source>
        <translation>%1 · %2%</translation>
    </message>
    <message>
        <source>picked by both networks</source>
        <translation>两个网络都选中</translation>
    </message>
    <message>
        <source>picked by the teacher only</source>
        <translation>仅教师网络选中</translation>
    </message>
    <message>
        <source>picked by the student only</source>
        <translation>仅学生网络选中</translation>
    </message>
    <message>
        <source>selected view (index · weight)</source>
        <translation>选中的视图（编号 · 权重）</translation>
    </message>
    <message>
        <source>Rig overview</source>
        <translation>相机阵列总览</translation>
    </message>
    <message>
        <source>Side view</source>
        <translation>侧视图</translation>
    </message>
    <message>
        <source>Top view</source>
        <translation>俯视图</translation>
    </message>
    <message>
        <source>Flying to virtual camera %1</source>
        <translation>正在飞往虚拟相机 %1</translation>
    </message>
    <message>
        <source>%1 · &lt;1%</source>
        <translation>%1 · &lt;1%</translation>
    </message>
</context>
<context>
    <name>hv::widgets::SelectionPanel</name>
    <message>
        <source>Student (LIGHT)</source>
        <translation>学生（LIGHT）</translation>
    </message>
    <message>
        <source>Teacher (SELECT)</source>
        <translation>教师（SELECT）</translation>
    </message>
    <message>
        <source>Uniform</source>
        <translation>均匀</translation>
    </message>
    <message>
        <source>Random</source>
        <translation>随机</translation>
    </message>
    <message>
        <source>Selector</source>
        <translation>选择器</translation>
    </message>
    <message>
        <source>Views N</source>
        <translation>视图数 N</translation>
    </message>
    <message>
        <source>Confidence-weighted</source>
        <translation>按置信度加权</translation>
    </message>
    <message>
        <source>Plain mean</source>
        <translation>简单平均</translation>
    </message>
    <message>
        <source>Fusion</source>
        <translation>融合</translation>
    </message>
    <message>
        <source>Cameras both pick: white; only the teacher: cyan; only the student: orange</source>
        <translation>两者都选的相机：白色；仅教师：青色；仅学生：橙色</translation>
    </message>
    <message>
        <source>&lt;small&gt;Model: %1&lt;/small&gt;</source>
        <translation>&lt;small&gt;模型：%1&lt;/small&gt;</translation>
    </message>
    <message>
        <source>Analysing…</source>
        <translation>正在分析…</translation>
    </message>
    <message>
        <source>&lt;b&gt;No estimate:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;无估计：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source> (errors %1 / %2 mm)</source>
        <translation>（误差 %1 / %2 mm）</translation>
    </message>
    <message>
        <source>&lt;br&gt;Picked view %1 shown in 3D</source>
        <translation>&lt;br&gt;所选视图 %1 显示在三维中</translation>
    </message>
    <message>
        <source>Compare teacher and student</source>
        <translation>比较教师与学生</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1-%2&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1-%2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;Views %1</source>
        <translation>&lt;br&gt;视图 %1</translation>
    </message>
    <message>
        <source> · fused error &lt;b&gt;%1 mm&lt;/b&gt;</source>
        <translation> · 融合误差 &lt;b&gt;%1 mm&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;Teacher vs student: %1 of %2 views shared, rank correlation %3</source>
        <translation>&lt;br&gt;教师与学生:%2 个视角中有 %1 个相同,排名相关 %3</translation>
    </message>
    <message>
        <source>Views %1</source>
        <translation>视角 %1</translation>
    </message>
</context>
<context>
    <name>hv::widgets::SkeletonStyle</name>
    <message>
        <source>ground truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>fused estimate</source>
        <translation>融合估计</translation>
    </message>
    <message>
        <source>picked view</source>
        <translation>选中的视图</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>已校正</translation>
    </message>
    <message>
        <source>second run</source>
        <translation>第二次运行</translation>
    </message>
</context>
<context>
    <name>hv::widgets::StudioDocument</name>
    <message>
        <source>The annotations could not be read (they start empty; the file is kept): %1</source>
        <translation>无法读取标注（从空白开始；文件保留）：%1</translation>
    </message>
    <message>
        <source>no model</source>
        <translation>无模型</translation>
    </message>
    <message>
        <source> — RANDOM, UNTRAINED WEIGHTS: the poses mean nothing</source>
        <translation> —— 随机、未训练的权重：姿态没有意义</translation>
    </message>
    <message>
        <source>analysed in the studio</source>
        <translation>在 Studio 中分析</translation>
    </message>
    <message>
        <source>analysed in the studio (cache: %1)</source>
        <translation>在 Studio 中分析（缓存：%1）</translation>
    </message>
    <message>
        <source>%1: model %2, options %3, written %4</source>
        <translation>%1：模型 %2，选项 %3，写于 %4</translation>
    </message>
    <message>
        <source>%1: model %2, options %3</source>
        <translation>%1：模型 %2，选项 %3</translation>
    </message>
    <message>
        <source>second run</source>
        <translation>第二次运行</translation>
    </message>
    <message>
        <source>The analysis cache could not be written (the analyses stay in memory): %1</source>
        <translation>无法写入分析缓存（分析结果保留在内存中）：%1</translation>
    </message>
    <message>
        <source>The crops are centred on the ground truth where labelled again: %1</source>
        <translation>有标注处裁剪重新以真值为中心:%1</translation>
    </message>
</context>
<context>
    <name>hv::widgets::SweepStatusLabel</name>
    <message>
        <source>starting…</source>
        <translation>正在开始…</translation>
    </message>
    <message>
        <source>%1/%2</source>
        <translation>%1/%2</translation>
    </message>
    <message>
        <source>%1 analysed</source>
        <translation>已分析 %1 帧</translation>
    </message>
</context>
<context>
    <name>hv::widgets::TimelineWidget</name>
    <message>
        <source>Fused error per frame (green: small, red: large, grey: unknown). Click to jump.</source>
        <translation>每帧的融合误差（绿：小，红：大，灰：未知）。点击跳转。</translation>
    </message>
    <message>
        <source>How far the two runs' fused poses are apart per frame (light: close, deep violet: far, grey: unknown). Click to jump.</source>
        <translation>每帧两次运行的融合姿态相差多远（浅色：接近，深紫：相差远，灰色：未知）。点击跳转。</translation>
    </message>
    <message>
        <source>Selecting the views of every frame… %1%</source>
        <translation>正在为每一帧选择视角… %1%</translation>
    </message>
</context>
<context>
    <name>hv::widgets::ViewGallery</name>
    <message>
        <source>The 25 virtual views appear here once the frame is analysed.</source>
        <translation>帧分析完成后，25 个虚拟视图将显示在这里。</translation>
    </message>
    <message>
        <source>View %1</source>
        <translation>视图 %1</translation>
    </message>
    <message>
        <source>Confidence: %1%</source>
        <translation>置信度：%1%</translation>
    </message>
    <message>
        <source>Selected: rank %1 of %2, fusion weight %3</source>
        <translation>已选中：第 %1 名 / 共 %2，融合权重 %3</translation>
    </message>
    <message>
        <source>Not selected</source>
        <translation>未选中</translation>
    </message>
    <message>
        <source>Error: %1 mm (mean over the joints)</source>
        <translation>误差：%1 mm（各关节平均）</translation>
    </message>
    <message>
        <source>Error: no ground truth</source>
        <translation>误差：无真值</translation>
    </message>
    <message>
        <source>Double-click to open it large</source>
        <translation>双击放大查看</translation>
    </message>
</context>
<context>
    <name>hv::widgets::ViewInspector</name>
    <message>
        <source>Virtual View %1 — frame %2</source>
        <translation>虚拟视图 %1 — 第 %2 帧</translation>
    </message>
    <message>
        <source>This frame is not analysed yet.</source>
        <translation>本帧尚未分析。</translation>
    </message>
    <message>
        <source>this view's estimate</source>
        <translation>本视图的估计</translation>
    </message>
    <message>
        <source>ground truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>corrected (drag to move)</source>
        <translation>已校正（拖动以移动）</translation>
    </message>
    <message>
        <source>Hover a joint for its name · ← → other views</source>
        <translation>悬停关节查看名称 · ← → 切换视图</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>已校正</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>second run (fused)</source>
        <translation>第二次运行(融合)</translation>
    </message>
</context>
</TS>
