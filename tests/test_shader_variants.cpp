// Tests for tools/shader_variants: the covering set of ray-tracing programs that CI
// validates with glslangValidator covers what it says: every pair of switch values the
// feature table allows, each view, each effect off, and nothing the table refuses.
#include "ShaderVariants.h"

#include "scene/Effects.h"
#include "shader/ShaderSource.h"

#include <QtTest>

#include <algorithm>
#include <set>
#include <string>

using namespace rt;
using namespace rt::variants;

namespace {

std::vector<ShaderFeatures> featureSets(const std::vector<ShaderVariant> &variants)
{
    std::vector<ShaderFeatures> sets;
    for (const ShaderVariant &v : variants)
        sets.push_back(v.features);
    return sets;
}

bool samePair(const SwitchPair &a, const SwitchPair &b)
{
    return a.first == b.first && a.firstOn == b.firstOn && a.second == b.second && a.secondOn == b.secondOn;
}

} // namespace

class ShaderVariantsTest : public QObject {
    Q_OBJECT

private slots:
    void everyVariantIsAProgramTheTableAllows()
    {
        for (const ShaderVariant &v : coveringVariants())
            QVERIFY2(tableAllows(v.features), v.label.c_str());
    }

    // Each switch is on and off beside each other one's on and off, where the table allows
    // the two together: 4 value pairs for most, fewer for dependent ones.
    void everyAllowedPairIsCovered()
    {
        const std::vector<ShaderVariant> variants = coveringVariants();
        const std::vector<SwitchPair> allowed = allowedPairs();
        const std::vector<SwitchPair> covered = coveredPairs(featureSets(variants));
        const int switches = static_cast<int>(switchNames().size());
        qInfo("%zu programs cover %zu of %zu allowed value pairs of %d switches (%d pairs at most)", variants.size(),
            covered.size(), allowed.size(), switches, switches * (switches - 1) / 2 * 4);
        for (const SwitchPair &p : allowed) {
            const bool found
                = std::any_of(covered.begin(), covered.end(), [&](const SwitchPair &c) { return samePair(c, p); });
            QVERIFY2(found,
                qPrintable(QStringLiteral("%1=%2 with %3=%4")
                               .arg(QString::fromStdString(switchNames()[p.first]))
                               .arg(p.firstOn)
                               .arg(QString::fromStdString(switchNames()[p.second]))
                               .arg(p.secondOn)));
        }
        // Dependencies take pairs away (shadows on with local shading off), never all of
        // a switch's: each is seen both on and off.
        QVERIFY(allowed.size() > static_cast<std::size_t>(switches * (switches - 1) / 2 * 3));
        QVERIFY(allowed.size() < static_cast<std::size_t>(switches * (switches - 1) / 2 * 4));
        QVERIFY(variants.size() < 40);
    }

    void pairsTheTableRefusesAreNotAllowed()
    {
        const std::vector<std::string> names = switchNames();
        const auto index = [&](const char *name) {
            return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
        };
        const std::vector<SwitchPair> allowed = allowedPairs();
        const auto isAllowed = [&](const char *a, bool aOn, const char *b, bool bOn) {
            SwitchPair p {index(a), aOn, index(b), bOn};
            if (p.first > p.second) {
                std::swap(p.first, p.second);
                std::swap(p.firstOn, p.secondOn);
            }
            return std::any_of(allowed.begin(), allowed.end(), [&](const SwitchPair &c) { return samePair(c, p); });
        };
        QVERIFY(!isAllowed("local_shading", false, "shadows", true));
        QVERIFY(!isAllowed("reflection", false, "refraction", true));
        QVERIFY(!isAllowed("spheres", false, "sphere_textures", true));
        QVERIFY(!isAllowed("triangles", true, "triangle_hierarchy", false));
        QVERIFY(isAllowed("local_shading", true, "shadows", true));
        QVERIFY(isAllowed("phong_only", true, "reflection", true)); // the baseline of a Phong scene
        QVERIFY(isAllowed("counts_compiled_in", true, "sphere_hierarchy", true));
    }

    void eachViewAndEachEffectOffHasItsProgram()
    {
        std::set<std::string> labels;
        std::set<std::string> defines;
        for (const ShaderVariant &v : coveringVariants()) {
            labels.insert(v.label);
            defines.insert(tracerProgramDefines(v.features, v.view));
        }
        for (const char *view : {"view_shaded", "view_heatmap", "view_normals", "view_depth", "view_id"})
            QVERIFY2(labels.count(view) == 1, view);
        for (const std::string &effect : effectNames())
            QVERIFY2(labels.count("effect_off_" + effect) == 1, effect.c_str());
        QCOMPARE(defines.size(), labels.size()); // no program twice
    }
};

QTEST_GUILESS_MAIN(ShaderVariantsTest)
#include "test_shader_variants.moc"
