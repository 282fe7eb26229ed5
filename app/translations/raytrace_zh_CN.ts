<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>KeyBindings</name>
    <message>
        <source>Controls</source>
        <translation>操作说明</translation>
    </message>
</context>
<context>
    <name>rt::AccuracyPanel</name>
    <message>
        <source>accuracy (F2): max depth %1 (+/-), queue %2 (G), min power %3 (M)</source>
        <translation>精度面板（F2）：最大深度 %1（+/-），队列 %2（G），最小能量 %3（M）</translation>
    </message>
    <message>
        <source>light samples %1 (L), %2 spp ([ ]), resolution 1/%3 (U); Shift+key: down</source>
        <translation>光源采样 %1（L），每像素 %2 次采样（[ ]），分辨率 1/%3（U）；Shift+键：减小</translation>
    </message>
    <message>
        <source>frame %1 ms, %2 rays, %3 Mrays/s</source>
        <translation>每帧 %1 毫秒，%2 条光线，每秒 %3 百万条光线</translation>
    </message>
    <message>
        <source>reference: converging at the scene&apos;s settings, pass %1/%2</source>
        <translation>参考图像：按场景设置收敛中，第 %1/%2 遍</translation>
    </message>
    <message>
        <source>PSNR: waiting for a frame</source>
        <translation>PSNR：等待新的一帧</translation>
    </message>
    <message>
        <source>PSNR: identical to the reference</source>
        <translation>PSNR：与参考图像相同</translation>
    </message>
    <message>
        <source>PSNR %1 dB against the %2-pass reference</source>
        <translation>PSNR %1 dB（对照 %2 遍收敛的参考图像）</translation>
    </message>
</context>
<context>
    <name>rt::RayTreePanel</name>
    <message>
        <source>primary</source>
        <translation>主光线</translation>
    </message>
    <message>
        <source>reflected</source>
        <translation>反射</translation>
    </message>
    <message>
        <source>refracted</source>
        <translation>折射</translation>
    </message>
    <message>
        <source>shadow</source>
        <translation>阴影</translation>
    </message>
    <message>
        <source>dropped: deeper than max depth</source>
        <translation>舍弃：超过最大深度</translation>
    </message>
    <message>
        <source>dropped: below min power</source>
        <translation>舍弃：低于最小强度</translation>
    </message>
    <message>
        <source>dropped: queue full</source>
        <translation>舍弃：队列已满</translation>
    </message>
    <message>
        <source>light %1 blocked by %2 at %3</source>
        <translation>光源 %1 被 %2 遮挡，距离 %3</translation>
    </message>
    <message>
        <source>reaches light %1</source>
        <translation>到达光源 %1</translation>
    </message>
    <message>
        <source>sky</source>
        <translation>天空</translation>
    </message>
    <message>
        <source>%1 entering at %2</source>
        <translation>%1，射入，距离 %2</translation>
    </message>
    <message>
        <source>%1 leaving at %2</source>
        <translation>%1，射出，距离 %2</translation>
    </message>
    <message>
        <source>%1, mirror</source>
        <translation>%1，镜面</translation>
    </message>
    <message>
        <source>%1, total internal reflection</source>
        <translation>%1，全反射</translation>
    </message>
    <message>
        <source>%1, Fresnel kr %2 kt %3</source>
        <translation>%1，菲涅耳 kr %2 kt %3</translation>
    </message>
    <message>
        <source> s%1</source>
        <translation> 样本%1</translation>
    </message>
    <message>
        <source> %1 d%2 p %3: %4</source>
        <translation> %1 深度%2 强度 %3：%4</translation>
    </message>
    <message>
        <source>; adds %1</source>
        <translation>；贡献 %1</translation>
    </message>
    <message>
        <source>rays of pixel %1,%2 (max depth %3, queue %4, min power %5; Y hides)</source>
        <translation>像素 %1,%2 的光线（最大深度 %3，队列 %4，最小强度 %5；Y 隐藏）</translation>
    </message>
    <message>
        <source>... %1 more rays (raytrace --explain %2,%3 lists them all)</source>
        <translation>……另有 %1 条光线（raytrace --explain %2,%3 列出全部）</translation>
    </message>
    <message>
        <source>%1 rays, %2 shadow, %3 dropped; sum of contributions = pixel value %4</source>
        <translation>共 %1 条光线，阴影 %2 条，舍弃 %3 条；贡献之和 = 像素值 %4</translation>
    </message>
</context>
<context>
    <name>rt::RayWindow</name>
    <message>
        <source>built-in scene</source>
        <translation>内置场景</translation>
    </message>
    <message>
        <source>cannot trace in this window: %1</source>
        <translation>无法在此窗口中进行光线追踪：%1</translation>
    </message>
    <message>
        <source>reload refused, still showing the last good scene:</source>
        <translation>重新加载被拒绝，仍显示上一个有效场景：</translation>
    </message>
    <message>
        <source>no scenes in %1</source>
        <translation>%1 中没有场景</translation>
    </message>
    <message>
        <source>no bundled skyboxes in %1</source>
        <translation>%1 中没有自带的天空盒</translation>
    </message>
    <message>
        <source>skybox %1</source>
        <translation>天空盒 %1</translation>
    </message>
    <message>
        <source>Phong only</source>
        <translation>仅 Phong 模型</translation>
    </message>
    <message>
        <source>ray tracing</source>
        <translation>光线追踪</translation>
    </message>
    <message>
        <source>screenshot failed: %1</source>
        <translation>截图失败：%1</translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>%1 - raytrace</source>
        <translation>%1 - 光线追踪</translation>
    </message>
    <message>
        <source>%1 (error) - raytrace</source>
        <translation>%1（出错）- 光线追踪</translation>
    </message>
    <message>
        <source>left click</source>
        <translation>单击左键</translation>
    </message>
    <message>
        <source>track: the mouse orbits the view (click again to leave)</source>
        <translation>跟踪：鼠标移动绕目标旋转视点（再次单击退出）</translation>
    </message>
    <message>
        <source>left drag</source>
        <translation>左键拖动</translation>
    </message>
    <message>
        <source>orbit the view around the target</source>
        <translation>视点绕目标旋转</translation>
    </message>
    <message>
        <source>right click, F11</source>
        <translation>单击右键、F11</translation>
    </message>
    <message>
        <source>fullscreen on / off</source>
        <translation>切换全屏</translation>
    </message>
    <message>
        <source>wheel</source>
        <translation>鼠标滚轴</translation>
    </message>
    <message>
        <source>closer / farther</source>
        <translation>视点拉近 / 拉远</translation>
    </message>
    <message>
        <source>W S, Up Down</source>
        <translation>W S、上 下</translation>
    </message>
    <message>
        <source>fly forward / back</source>
        <translation>向前 / 向后移动</translation>
    </message>
    <message>
        <source>A D, Left Right</source>
        <translation>A D、左 右</translation>
    </message>
    <message>
        <source>fly left / right</source>
        <translation>向左 / 向右移动</translation>
    </message>
    <message>
        <source>Q E</source>
        <translation>Q E</translation>
    </message>
    <message>
        <source>fly down / up</source>
        <translation>向下 / 向上移动</translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>reset the view to the scene&apos;s camera</source>
        <translation>视点复位到场景文件中的相机</translation>
    </message>
    <message>
        <source>T</source>
        <translation>T</translation>
    </message>
    <message>
        <source>ray tracing / Phong only</source>
        <translation>光线追踪 / 仅 Phong 模型</translation>
    </message>
    <message>
        <source>+</source>
        <translation>+</translation>
    </message>
    <message>
        <source>max depth up</source>
        <translation>最大深度加一</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>max depth down</source>
        <translation>最大深度减一</translation>
    </message>
    <message>
        <source>]</source>
        <translation>]</translation>
    </message>
    <message>
        <source>samples per pixel up</source>
        <translation>每像素采样数加倍</translation>
    </message>
    <message>
        <source>[</source>
        <translation>[</translation>
    </message>
    <message>
        <source>samples per pixel down</source>
        <translation>每像素采样数减半</translation>
    </message>
    <message>
        <source>N, Shift+N</source>
        <translation>N、Shift+N</translation>
    </message>
    <message>
        <source>next / previous scene in scenes/</source>
        <translation>scenes/ 中的下一个 / 上一个场景</translation>
    </message>
    <message>
        <source>K, Shift+K</source>
        <translation>K、Shift+K</translation>
    </message>
    <message>
        <source>next / previous skybox</source>
        <translation>下一个 / 上一个天空盒</translation>
    </message>
    <message>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <source>screenshot (PNG, the traced frame)</source>
        <translation>截图（PNG，光线追踪的画面）</translation>
    </message>
    <message>
        <source>I</source>
        <translation>I</translation>
    </message>
    <message>
        <source>info overlay on / off</source>
        <translation>显示 / 隐藏信息</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>this help</source>
        <translation>本帮助</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>leave tracking, then fullscreen, then quit</source>
        <translation>退出跟踪，再退出全屏，再退出程序</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>移动中</translation>
    </message>
    <message>
        <source>converged, idle</source>
        <translation>已收敛，停止绘制</translation>
    </message>
    <message>
        <source>refining</source>
        <translation>逐步细化中</translation>
    </message>
    <message>
        <source>%1 ms/frame   pass %2/%3 (%4)</source>
        <translation>每帧 %1 毫秒   第 %2/%3 遍（%4）</translation>
    </message>
    <message>
        <source>traced %1x%2 of %3x%4 (scale %5), budget %6 ms while moving</source>
        <translation>追踪分辨率 %1x%2，窗口 %3x%4（比例 %5），移动时每帧预算 %6 毫秒</translation>
    </message>
    <message>
        <source>%1, max depth %2, %3 spp</source>
        <translation>%1，最大深度 %2，每像素 %3 次采样</translation>
    </message>
    <message>
        <source>shader: %1</source>
        <translation>着色器：%1</translation>
    </message>
    <message>
        <source>shader, every effect (--no-specialize): %1</source>
        <translation>着色器，编入全部效果（--no-specialize）：%1</translation>
    </message>
    <message>
        <source>OpenGL %1 core, GLSL %2</source>
        <translation>OpenGL %1 core，GLSL %2</translation>
    </message>
    <message>
        <source>F1 help</source>
        <translation>F1 帮助</translation>
    </message>
    <message>
        <source>material %1</source>
        <translation>材质 %1</translation>
    </message>
    <message>
        <source>Space</source>
        <translation>空格</translation>
    </message>
    <message>
        <source>pause / resume a moving scene</source>
        <translation>暂停 / 继续运动的场景</translation>
    </message>
    <message>
        <source>1 - 9</source>
        <translation>1 - 9</translation>
    </message>
    <message>
        <source>a moving ball&apos;s material (the scene&apos;s key_materials)</source>
        <translation>运动小球的材质（场景的 key_materials）</translation>
    </message>
    <message>
        <source>t = %1 s, %2 (Space)</source>
        <translation>t = %1 秒，%2（空格）</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>keeping the view failed: %1: %2</source>
        <translation>保存视点失败：%1：%2</translation>
    </message>
    <message>
        <source>view kept in %1 (raytrace --render SCENE --camera FILE)</source>
        <translation>视点已保存到 %1（raytrace --render 场景 --camera 文件）</translation>
    </message>
    <message>
        <source>max depth %1, queue %2, min power %3, %4 light samples, %5 spp, resolution 1/%6</source>
        <translation>最大深度 %1，队列 %2，最小能量 %3，光源采样 %4，每像素 %5 次采样，分辨率 1/%6</translation>
    </message>
    <message>
        <source>reference: none for this view; F2 twice takes one at the settings shown</source>
        <translation>参考图像：此视点尚无；按两次 F2 以当前设置重新生成</translation>
    </message>
    <message>
        <source>G, Shift+G</source>
        <translation>G、Shift+G</translation>
    </message>
    <message>
        <source>queue size up / down</source>
        <translation>队列长度加倍 / 减半</translation>
    </message>
    <message>
        <source>M, Shift+M</source>
        <translation>M、Shift+M</translation>
    </message>
    <message>
        <source>min power x10 / /10</source>
        <translation>最小能量乘以 10 / 除以 10</translation>
    </message>
    <message>
        <source>L, Shift+L</source>
        <translation>L、Shift+L</translation>
    </message>
    <message>
        <source>light samples up / down (area lights)</source>
        <translation>光源采样数加倍 / 减半（面光源）</translation>
    </message>
    <message>
        <source>U, Shift+U</source>
        <translation>U、Shift+U</translation>
    </message>
    <message>
        <source>resolution up / down (still frames)</source>
        <translation>分辨率提高 / 降低（静止画面）</translation>
    </message>
    <message>
        <source>F2</source>
        <translation>F2</translation>
    </message>
    <message>
        <source>accuracy panel: frame time, rays/s, PSNR against the converged view</source>
        <translation>精度面板：帧时间、每秒光线数、与收敛画面对比的 PSNR</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>next view: picture, cost heatmap, normals, depth, object id</source>
        <translation>下一个视图：画面、代价热力图、法线、深度、物体编号</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>split: Phong only left, ray tracing right (drag the divider)</source>
        <translation>分屏：左侧仅 Phong 模型，右侧光线追踪（可拖动分隔线）</translation>
    </message>
    <message>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <source>reflection on / off (all secondary rays)</source>
        <translation>开 / 关反射（所有次级光线）</translation>
    </message>
    <message>
        <source>reflection</source>
        <translation>反射</translation>
    </message>
    <message>
        <source>F6</source>
        <translation>F6</translation>
    </message>
    <message>
        <source>refraction on / off (glass reflects as a mirror)</source>
        <translation>开 / 关折射（玻璃按镜面反射）</translation>
    </message>
    <message>
        <source>refraction</source>
        <translation>折射</translation>
    </message>
    <message>
        <source>F7</source>
        <translation>F7</translation>
    </message>
    <message>
        <source>shadows on / off</source>
        <translation>开 / 关阴影</translation>
    </message>
    <message>
        <source>shadows</source>
        <translation>阴影</translation>
    </message>
    <message>
        <source>F8</source>
        <translation>F8</translation>
    </message>
    <message>
        <source>local term on / off (ambient, diffuse, specular)</source>
        <translation>局部光照 开 / 关（环境光、漫反射、镜面反射）</translation>
    </message>
    <message>
        <source>local term</source>
        <translation>局部光照</translation>
    </message>
    <message>
        <source>C</source>
        <translation>C</translation>
    </message>
    <message>
        <source>keep this view: camera and settings to a .view.json (--camera)</source>
        <translation>保存当前视点：相机与设置写入 .view.json（--camera）</translation>
    </message>
    <message>
        <source>split comparison off</source>
        <translation>分屏对比 关</translation>
    </message>
    <message>
        <source>split: Phong only | ray tracing</source>
        <translation>分屏：仅 Phong | 光线追踪</translation>
    </message>
    <message>
        <source>split: left Phong only (document 5.6), right ray tracing; drag the divider</source>
        <translation>分屏：左边仅 Phong（文档 5.6），右边光线追踪；拖动分隔线</translation>
    </message>
    <message>
        <source>Phong only is the local term of the first hit times phong_factor, and no ray leaves it: a mirror or glass ball (phong_factor 0) has no local term there and is black, a partly local one is dimmed</source>
        <translation>保存视点：相机与设置写入 .view.json（--camera）</translation>
    </message>
    <message>
        <source>picture</source>
        <translation>画面</translation>
    </message>
    <message>
        <source>cost heatmap (rays per pixel)</source>
        <translation>代价热图（每像素光线数）</translation>
    </message>
    <message>
        <source>normals</source>
        <translation>法线</translation>
    </message>
    <message>
        <source>depth</source>
        <translation>深度</translation>
    </message>
    <message>
        <source>object id</source>
        <translation>物体编号</translation>
    </message>
    <message>
        <source>view: %1</source>
        <translation>视图：%1</translation>
    </message>
    <message>
        <source>%1 on</source>
        <translation>%1 开</translation>
    </message>
    <message>
        <source>%1 off</source>
        <translation>%1 关</translation>
    </message>
    <message>
        <source>view: %1 (V: next view)</source>
        <translation>视图：%1（V：下一个视图）</translation>
    </message>
    <message>
        <source>rays this frame: %1 queue + %2 shadow = %3; costliest pixel %4</source>
        <translation>本帧光线：队列 %1 + 阴影 %2 = %3；最贵的像素 %4 条</translation>
    </message>
    <message>
        <source>effects off: %1 (F5-F8)</source>
        <translation>已关闭的效果：%1（F5-F8）</translation>
    </message>
    <message>
        <source>Y, then click</source>
        <translation>Y，然后单击</translation>
    </message>
    <message>
        <source>a pixel&apos;s rays: its ray tree drawn in the scene and listed (Y hides it)</source>
        <translation>一个像素的光线：在场景中画出并列出其光线树（Y 隐藏）</translation>
    </message>
    <message>
        <source>click a pixel to see its rays (Y: cancel)</source>
        <translation>单击一个像素查看其光线（Y：取消）</translation>
    </message>
    <message>
        <source>rays of pixel %1,%2</source>
        <translation>像素 %1,%2 的光线</translation>
    </message>
</context>
<context>
    <name>rt::bounce::BounceWindow</name>
    <message>
        <source>Space</source>
        <translation>空格</translation>
    </message>
    <message>
        <source>pause / resume</source>
        <translation>暂停 / 继续</translation>
    </message>
    <message>
        <source>1 - 5</source>
        <translation>1 - 5</translation>
    </message>
    <message>
        <source>material: chrome, brass, bronze, obsidian, cyan-magenta-yellow</source>
        <translation>材质：铬、黄铜、青铜、黑曜石、青-品红-黄</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>light around the ball, one way</source>
        <translation>光源绕小球转动（一个方向）</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>light around the ball, the other way</source>
        <translation>光源绕小球转动（另一个方向）</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>next skybox</source>
        <translation>下一个天空盒</translation>
    </message>
    <message>
        <source>E</source>
        <translation>E</translation>
    </message>
    <message>
        <source>endless bouncing on / off</source>
        <translation>开启 / 关闭无休止反弹</translation>
    </message>
    <message>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <source>drop the ball again</source>
        <translation>重新放下小球</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>this help</source>
        <translation>本帮助</translation>
    </message>
    <message>
        <source>Esc</source>
        <translation>Esc</translation>
    </message>
    <message>
        <source>quit</source>
        <translation>退出程序</translation>
    </message>
    <message>
        <source>%1 frames/s   F1 help</source>
        <translation>每秒 %1 帧   F1 帮助</translation>
    </message>
    <message>
        <source>bounce_demo: %1</source>
        <translation>小球反弹演示：%1</translation>
    </message>
    <message>
        <source>, sky %1</source>
        <translation>，天空盒 %1</translation>
    </message>
    <message>
        <source> (paused)</source>
        <translation>（已暂停）</translation>
    </message>
</context>
</TS>
