// Keeps the window interactive on a slow GL (llvmpipe): while the view moves, frames
// are traced at a lower internal resolution so that each stays within a frame-time
// budget; at rest the window goes back to full resolution and refines.
//
// Pure: the window reports each frame's time and the scale it was traced at, and asks
// for the scale of the next moving frame. The cost model is the tracer's: time grows
// with the number of traced pixels, the square of the linear scale.
#pragma once

namespace rt {

class ResolutionGovernor {
public:
    static constexpr double defaultBudgetMs = 50.0; // 20 frames per second while moving
    // A quarter of each side (1/16 of the pixels): below that the picture is mush and
    // fixed per-frame costs dominate anyway.
    static constexpr double defaultMinScale = 0.25;
    // Scales are multiples of this, so the render size does not flicker between
    // neighbours with every small change in measured time.
    static constexpr double scaleStep = 1.0 / 32.0;

    explicit ResolutionGovernor(double budgetMs = defaultBudgetMs, double minScale = defaultMinScale);

    // A frame traced at linear scale (0, 1] took this long, start of paint to finish.
    void addFrame(double milliseconds, double scale);

    // Forgets the cost: the scene, the shader or the window size changed.
    void reset();

    // The linear scale for the next moving frame: the largest step that fits the
    // budget by the current cost estimate, within [minScale, 1]; 1 before any frame.
    double scale() const;

    double budgetMs() const { return m_budgetMs; }
    double minScale() const { return m_minScale; }
    // Estimated time of one frame at full resolution (0 before any frame).
    double fullFrameMs() const { return m_fullFrameMs; }

private:
    double m_budgetMs;
    double m_minScale;
    double m_fullFrameMs = 0.0;
};

} // namespace rt
