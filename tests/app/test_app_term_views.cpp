// The one-click term views are term toggles, and each reproduces its part of the reference's sum.
#include "term_views.h"

#include "shadelab/reference.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace shadelab::app {
namespace {

TEST(TermViews, EachViewSwitchesOnExactlyItsTerms) {
    EXPECT_EQ(termsFor(TermView::AmbientOnly), (Terms{true, false, false}));
    EXPECT_EQ(termsFor(TermView::DiffuseOnly), (Terms{false, true, false}));
    EXPECT_EQ(termsFor(TermView::SpecularOnly), (Terms{false, false, true}));
    EXPECT_EQ(termsFor(TermView::Sum), (Terms{true, true, true}));
}

TEST(TermViews, TermsAreRecognisedAsTheirView) {
    for (TermView view : kTermViews) EXPECT_EQ(termViewOf(termsFor(view)), view) << label(view);
    EXPECT_FALSE(termViewOf(Terms{true, true, false}).has_value()) << "ambient + diffuse is none of the four";
    EXPECT_FALSE(termViewOf(Terms{false, false, false}).has_value());
}

TEST(TermViews, LabelsAndFormulasAreDistinct) {
    std::set<std::string> labels, formulas;
    for (TermView view : kTermViews) {
        labels.insert(label(view));
        formulas.insert(formula(view));
    }
    EXPECT_EQ(labels.size(), kTermViews.size());
    EXPECT_EQ(formulas.size(), kTermViews.size());
}

// The three single-term views add up to the sum view, pixel by pixel, in the reference.
TEST(TermViews, TheSingleTermViewsAddUpToTheSum) {
    Scene scene = defaultScene();
    const Vec3 eye = scene.camera.eye;
    for (const Vec3& normal : {Vec3(0, 0, 1), Vec3(0.3, 0.5, 0.8), Vec3(-0.6, 0.2, 0.7)}) {
        const Vec3 point = normal * 0.9;
        Vec3 parts{0.0};
        for (TermView view : {TermView::AmbientOnly, TermView::DiffuseOnly, TermView::SpecularOnly}) {
            scene.options.terms = termsFor(view);
            parts += shadeColor(scene, point, normal, eye);
        }
        scene.options.terms = termsFor(TermView::Sum);
        const Vec3 sum = shadeColor(scene, point, normal, eye);
        EXPECT_NEAR(parts.x, sum.x, 1e-12);
        EXPECT_NEAR(parts.y, sum.y, 1e-12);
        EXPECT_NEAR(parts.z, sum.z, 1e-12);
        scene.options.terms = termsFor(TermView::SpecularOnly);
        EXPECT_LT(shadeColor(scene, point, normal, eye).x, sum.x) << "one term alone is less than the sum";
    }
}

}  // namespace
}  // namespace shadelab::app
