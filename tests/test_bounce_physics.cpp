// Tests for app/motion/BallPhysics (bounce_demo's ball): the ball's motion against the formulas of free fall
// and of bounces with a coefficient of restitution, and pause/resume in the scene's timer.
#include "BounceScene.h"
#include "SceneLayout.h"
#include "motion/BallPhysics.h"

#include <QtTest>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace rt::bounce;
using namespace rt::motion;

namespace {

constexpr double g = 9.81;
constexpr double radius = 0.5;
constexpr double dropHeight = 2.0;

BallParams params(double restitution)
{
    return {radius, g, restitution};
}

// Mechanical energy per unit mass above the resting ball: g (h - r) + v^2 / 2.
double energy(const BallPhysics &ball)
{
    return g * (ball.height() - radius) + 0.5 * ball.velocity() * ball.velocity();
}

// The drop from rest: first impact after t1 = sqrt(2 (H - r) / g), at speed w = g t1.
double firstImpactTime()
{
    return std::sqrt(2.0 * (dropHeight - radius) / g);
}

// With restitution 1 the ball repeats the drop with period 2 t1, at the top at t = k 2 t1:
// h(t) = H - g tau^2 / 2, tau the time to the nearest top.
double endlessHeight(double t)
{
    const double period = 2.0 * firstImpactTime();
    const double tau = t - period * std::round(t / period);
    return dropHeight - 0.5 * g * tau * tau;
}

} // namespace

class BallPhysicsTest : public QObject {
    Q_OBJECT
private slots:
    void heightNeverBelowRadius_data()
    {
        QTest::addColumn<double>("restitution");
        QTest::newRow("endless") << 1.0;
        QTest::newRow("0.8") << 0.8;
        QTest::newRow("0.3") << 0.3;
        QTest::newRow("dead") << 0.0;
    }
    void heightNeverBelowRadius()
    {
        QFETCH(double, restitution);
        BallPhysics ball(params(restitution), dropHeight);
        std::mt19937 random(1234);
        std::uniform_real_distribution<double> frame(0.0, 0.05);
        std::uniform_real_distribution<double> longFrame(0.0, 3.0);
        double lowest = ball.height();
        for (int i = 0; i < 20000; ++i) {
            ball.advance(i % 100 == 0 ? longFrame(random) : frame(random));
            lowest = std::min(lowest, ball.height());
            QVERIFY2(ball.height() >= radius,
                qPrintable(QStringLiteral("h = %1 at t = %2").arg(ball.height(), 0, 'g', 17).arg(ball.time())));
        }
        // Exactly at the impacts too, where h - r is computed from a vanishing product.
        BallPhysics atImpacts(params(1.0), dropHeight);
        for (int k = 0; k < 1000; ++k) {
            atImpacts.advance((k == 0 ? 1.0 : 2.0) * firstImpactTime());
            QVERIFY(atImpacts.height() >= radius);
            QVERIFY(atImpacts.height() - radius < 1e-9);
        }
        qInfo("lowest centre height %.17g (radius %.1f)", lowest, radius);
    }

    void followsFreeFallBetweenBounces()
    {
        // Before the first impact: h = H - g t^2 / 2, v = -g t.
        BallPhysics ball(params(0.8), dropHeight);
        ball.advance(0.3);
        QVERIFY(std::abs(ball.height() - (dropHeight - 0.5 * g * 0.09)) < 1e-12);
        QVERIFY(std::abs(ball.velocity() + g * 0.3) < 1e-12);
        QCOMPARE(ball.bounces(), 0LL);
    }

    void reboundSpeedIsRestitutionTimesImpactSpeed()
    {
        const double e = 0.8;
        const double impactSpeed = g * firstImpactTime();
        BallPhysics ball(params(e), dropHeight);
        const double after = 0.01;
        ball.advance(firstImpactTime() + after);
        QCOMPARE(ball.bounces(), 1LL);
        QVERIFY(std::abs(ball.velocity() - (e * impactSpeed - g * after)) < 1e-9);
        QVERIFY(std::abs(ball.height() - (radius + e * impactSpeed * after - 0.5 * g * after * after)) < 1e-9);
    }

    void energyNeverIncreases()
    {
        // Between bounces energy is conserved; bounce k multiplies it by e^2.
        const double e = 0.8;
        BallPhysics ball(params(e), dropHeight);
        const double initial = energy(ball);
        double previous = initial;
        for (int i = 0; i < 60 * 30; ++i) {
            ball.advance(1.0 / 60.0);
            const double now = energy(ball);
            QVERIFY2(now <= previous + 1e-12 * initial,
                qPrintable(
                    QStringLiteral("energy rose from %1 to %2 at t = %3").arg(previous).arg(now).arg(ball.time())));
            const double expected = initial * std::pow(e * e, static_cast<double>(ball.bounces()));
            QVERIFY(std::abs(now - expected) <= 1e-9 * initial);
            previous = now;
        }
        QVERIFY(ball.atRest());
        QCOMPARE(energy(ball), 0.0);
    }

    void endlessBounceKeepsItsEnergyForAMillionBounces()
    {
        BallPhysics ball(params(1.0), dropHeight);
        const double initial = energy(ball);
        const double period = 2.0 * firstImpactTime();
        // A million bounces in steps of a thousand periods and a bit, then on to a top.
        double worst = 0.0;
        for (int i = 0; i < 1000; ++i) {
            ball.advance(1000.0 * period + (i % 2 == 0 ? 0.123 : -0.123));
            worst = std::max(worst, std::abs(energy(ball) - initial) / initial);
        }
        ball.advance(1000001.0 * period - ball.time());
        QVERIFY(std::abs(ball.bounces() - 1000001LL) <= 1);
        worst = std::max(worst, std::abs(energy(ball) - initial) / initial);
        qInfo("after %lld bounces: worst relative energy error %.3g, top height %.17g", ball.bounces(), worst,
            ball.height());
        QVERIFY(worst < 1e-9);
        QVERIFY(std::abs(ball.height() - dropHeight) < 1e-9 * dropHeight);
    }

    void endlessBounceMatchesTheClosedForm()
    {
        // One long frame lands where the periodic solution says, without tunnelling.
        for (double t : {0.1, 0.5529, 1.9, 77.7, 1000.123, 86400.5}) {
            BallPhysics ball(params(1.0), dropHeight);
            ball.advance(t);
            QVERIFY2(std::abs(ball.height() - endlessHeight(t)) < 1e-9,
                qPrintable(QStringLiteral("t = %1: %2 vs %3").arg(t).arg(ball.height()).arg(endlessHeight(t))));
        }
    }

    void oneLongStepEqualsManySmallSteps_data()
    {
        QTest::addColumn<double>("restitution");
        QTest::newRow("endless") << 1.0;
        QTest::newRow("0.9") << 0.9;
        QTest::newRow("0.8") << 0.8;
    }
    void oneLongStepEqualsManySmallSteps()
    {
        QFETCH(double, restitution);
        BallPhysics once(params(restitution), dropHeight);
        BallPhysics often(params(restitution), dropHeight);
        once.advance(10.0);
        for (int i = 0; i < 10000; ++i)
            often.advance(1e-3);
        qInfo("10 s: h %.15f v %.15f bounces %lld | 10^4 x 1 ms: h %.15f v %.15f bounces %lld", once.height(),
            once.velocity(), once.bounces(), often.height(), often.velocity(), often.bounces());
        QCOMPARE(once.bounces(), often.bounces());
        QVERIFY(std::abs(once.height() - often.height()) < 1e-9);
        QVERIFY(std::abs(once.velocity() - often.velocity()) < 1e-9);
    }

    void dampedBallComesToRestAtTheLimitOfItsBounces()
    {
        // Impacts at t1, then flights of 2 w e^k / g: they sum to t1 (1 + e) / (1 - e).
        const double e = 0.5;
        const double restTime = firstImpactTime() * (1.0 + e) / (1.0 - e);
        BallPhysics ball(params(e), dropHeight);
        ball.advance(0.99 * restTime);
        QVERIFY(!ball.atRest());
        ball.advance(0.02 * restTime);
        QVERIFY(ball.atRest());
        QCOMPARE(ball.height(), radius);
        QCOMPARE(ball.velocity(), 0.0);
        ball.advance(1e6);
        QCOMPARE(ball.height(), radius);
    }

    void pauseAndResumeChangeNothing()
    {
        // The window feeds TimerFunc the wall time of every tick, paused or not.
        SceneOptions options;
        BounceScene paused(options);
        BounceScene straight(options);
        paused.TimerFunc(1.3);
        paused.KeyboardFunc(' ', 0, 0);
        QVERIFY(paused.paused());
        const double heightAtPause = paused.ball().height();
        for (int i = 0; i < 300; ++i)
            paused.TimerFunc(1.0 / 60.0);
        QCOMPARE(paused.ball().time(), 1.3);
        QCOMPARE(paused.ball().height(), heightAtPause);
        paused.KeyboardFunc(' ', 0, 0);
        QVERIFY(!paused.paused());
        paused.TimerFunc(2.2);
        straight.TimerFunc(3.5);
        QVERIFY(std::abs(paused.ball().time() - 3.5) < 1e-12);
        QVERIFY(std::abs(paused.ball().height() - straight.ball().height()) < 1e-9);
        QVERIFY(std::abs(paused.ball().velocity() - straight.ball().velocity()) < 1e-9);
        QCOMPARE(paused.ball().bounces(), straight.ball().bounces());
    }

    void demoDropsTheBallWithTheLayoutsNumbers()
    {
        const BounceScene scene {SceneOptions {}};
        QCOMPARE(scene.ball().height(), layout::dropHeight);
        QCOMPARE(scene.ball().params().radius, layout::ballRadius);
        QCOMPARE(scene.ball().params().restitution, 1.0);
    }

    void refusesImpossibleBalls()
    {
        QVERIFY_EXCEPTION_THROWN(BallPhysics(params(1.0), 0.4), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(BallPhysics(params(1.5), dropHeight), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(BallPhysics(params(-0.1), dropHeight), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(BallPhysics({radius, 0.0, 1.0}, dropHeight), std::invalid_argument);
        BallPhysics ball(params(1.0), dropHeight);
        QVERIFY_EXCEPTION_THROWN(ball.advance(-1.0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(ball.advance(std::nan("")), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(BallPhysicsTest)
#include "test_bounce_physics.moc"
