// Tests of the classic OpenGL material table and the lecture's material rules (materials.h).
#include "shadelab/materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace shadelab {
namespace {

void expectMaterial(std::string_view name, const Vec3& ambient, const Vec3& diffuse, const Vec3& specular,
                    double shininess) {
    const std::optional<Material> m = findMaterial(name);
    ASSERT_TRUE(m.has_value()) << name;
    // The published digits, compared exactly: the table must not round or rescale them.
    EXPECT_EQ(m->ambient, ambient) << name;
    EXPECT_EQ(m->diffuse, diffuse) << name;
    EXPECT_EQ(m->specular, specular) << name;
    EXPECT_EQ(m->shininess, shininess) << name;
}

TEST(MaterialLibrary, HasEveryClassicEntryOnce) {
    const char* expected[] = {"emerald", "jade", "obsidian", "pearl", "ruby", "turquoise", "brass", "bronze",
                              "chrome", "copper", "gold", "silver",
                              "black plastic", "cyan plastic", "green plastic", "red plastic", "white plastic",
                              "yellow plastic",
                              "black rubber", "cyan rubber", "green rubber", "red rubber", "white rubber",
                              "yellow rubber",
                              "polished bronze", "polished copper", "polished gold", "polished silver"};
    const auto library = materialLibrary();
    ASSERT_EQ(library.size(), std::size(expected));
    std::set<std::string_view> names;
    for (std::size_t i = 0; i < library.size(); ++i) {
        EXPECT_EQ(library[i].name, expected[i]) << "entry " << i;  // in the table's order
        names.insert(library[i].name);
    }
    EXPECT_EQ(names.size(), library.size());  // no duplicates
}

TEST(MaterialLibrary, PublishedValuesExactly) {
    // Shininess in the teapots table is a fraction of 128: gold 0.4 -> 51.2, chrome 0.6 -> 76.8,
    // plastics 0.25 -> 32, rubbers 0.078125 -> 10, brass 0.21794872 -> 27.89743616.
    expectMaterial("gold", {0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648}, {0.628281, 0.555802, 0.366065},
                   51.2);
    expectMaterial("chrome", {0.25, 0.25, 0.25}, {0.4, 0.4, 0.4}, {0.774597, 0.774597, 0.774597}, 76.8);
    expectMaterial("red plastic", {0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {0.7, 0.6, 0.6}, 32.0);
    expectMaterial("emerald", {0.0215, 0.1745, 0.0215}, {0.07568, 0.61424, 0.07568}, {0.633, 0.727811, 0.633}, 76.8);
    expectMaterial("pearl", {0.25, 0.20725, 0.20725}, {1.0, 0.829, 0.829}, {0.296648, 0.296648, 0.296648},
                   0.088 * 128.0);
    expectMaterial("brass", {0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725},
                   {0.992157, 0.941176, 0.807843}, 0.21794872 * 128.0);
    expectMaterial("cyan plastic", {0.0, 0.1, 0.06}, {0.0, 0.50980392, 0.50980392},
                   {0.50196078, 0.50196078, 0.50196078}, 32.0);
    expectMaterial("green rubber", {0.0, 0.05, 0.0}, {0.4, 0.5, 0.4}, {0.04, 0.7, 0.04}, 10.0);
    expectMaterial("polished silver", {0.23125, 0.23125, 0.23125}, {0.2775, 0.2775, 0.2775},
                   {0.773911, 0.773911, 0.773911}, 89.6);
    expectMaterial("polished gold", {0.24725, 0.2245, 0.0645}, {0.34615, 0.3143, 0.0903},
                   {0.797357, 0.723991, 0.208006}, 83.2);
    EXPECT_NEAR(findMaterial("brass")->shininess, 27.89743616, 1e-12);
}

TEST(MaterialLibrary, EveryEntryIsAValidMaterial) {
    for (const NamedMaterial& entry : materialLibrary()) {
        for (const Vec3* c : {&entry.material.ambient, &entry.material.diffuse, &entry.material.specular})
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_GE((*c)[ch], 0.0) << entry.name;
                EXPECT_LE((*c)[ch], 1.0) << entry.name;
            }
        EXPECT_GT(entry.material.shininess, 0.0) << entry.name;
        EXPECT_LE(entry.material.shininess, 128.0) << entry.name;  // classic OpenGL's range
    }
}

TEST(MaterialLibrary, UnknownNamesAreNotFound) {
    EXPECT_FALSE(findMaterial("unobtainium").has_value());
    EXPECT_FALSE(findMaterial("Gold").has_value());  // names are lower-case
    EXPECT_FALSE(findMaterial("").has_value());
}

TEST(MaterialRules, LinkAmbientToDiffuse) {
    const Material gold = *findMaterial("gold");
    const Material linked = linkAmbientToDiffuse(gold);
    EXPECT_EQ(linked.ambient, gold.diffuse);
    EXPECT_EQ(linked.diffuse, gold.diffuse);
    EXPECT_EQ(linked.specular, gold.specular);
    EXPECT_EQ(linked.shininess, gold.shininess);
}

TEST(MaterialRules, MetalHighlightTakesTheMaterialColour) {
    const Material copper = *findMaterial("copper");
    const Material metal = makeMetal(copper);
    EXPECT_EQ(metal.specular, copper.diffuse);
    EXPECT_EQ(metal.ambient, copper.ambient);
    EXPECT_EQ(metal.shininess, copper.shininess);
}

TEST(MaterialRules, PlasticHighlightIsGrey) {
    const Material ruby = *findMaterial("ruby");
    EXPECT_EQ(makePlastic(ruby).specular, Vec3(0.5, 0.5, 0.5));
    const Material plastic = makePlastic(ruby, 0.7);
    EXPECT_EQ(plastic.specular, Vec3(0.7, 0.7, 0.7));
    EXPECT_EQ(plastic.diffuse, ruby.diffuse);
    try {
        makePlastic(ruby, -0.1);
        FAIL() << "a negative grey must be refused";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("grey"), std::string::npos) << e.what();
    }
    EXPECT_THROW(makePlastic(ruby, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace shadelab
