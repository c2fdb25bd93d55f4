// Per-frame OBJ sequences: .mtl mapping, frame/file mapping, missing files, hold, prefetch.

#include "sequences/obj_sequence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "sequences/obj_mesh.h"
#include "tests/support/error_text.h"
#include "tests/support/obj_sequence_files.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

bool same_scene(const FrameScene& a, const FrameScene& b) {
    return a.triangles.size() == b.triangles.size() &&
           std::memcmp(a.triangles.data(), b.triangles.data(),
                       a.triangles.size() * sizeof(Triangle)) == 0 &&
           a.material_ids == b.material_ids && a.normals == b.normals &&
           a.materials.size() == b.materials.size();
}

// ---- .mtl mapping ---------------------------------------------------------------------------

TEST(MtlMapping, EachKeyMapsToItsMaterialField) {
    MtlValues v;
    v.kd[0] = 0.1f, v.kd[1] = 0.2f, v.kd[2] = 0.3f;
    v.ks[0] = 0.3f, v.ks[1] = 0.6f, v.ks[2] = 0.9f;
    v.ke[0] = 2.0f;
    v.ns = 80.0f;
    v.ni = 1.33f;
    v.d = 0.25f;
    const Material m = material_from_mtl(v);
    EXPECT_EQ(m.base_color, glm::vec3(0.1f, 0.2f, 0.3f));  // Kd
    EXPECT_FLOAT_EQ(m.specular, 0.6f);                     // Ks, mean
    EXPECT_EQ(m.shininess, 80.0f);                         // Ns
    EXPECT_EQ(m.ior, 1.33f);                               // Ni
    EXPECT_FLOAT_EQ(m.transmission, 0.75f);                // 1 - d
    EXPECT_EQ(m.emission, glm::vec3(2.0f, 0.0f, 0.0f));    // Ke
    EXPECT_EQ(m.mirror, 0.0f);
}

TEST(MtlMapping, IllumModelsSelectMirrorAndGlass) {
    MtlValues v;
    v.illum = 3;
    EXPECT_EQ(material_from_mtl(v).mirror, 1.0f);  // black Ks: a full mirror
    v.ks[0] = v.ks[1] = v.ks[2] = 0.5f;
    EXPECT_EQ(material_from_mtl(v).mirror, 0.5f);  // scaled by Ks
    v.illum = 5;
    EXPECT_EQ(material_from_mtl(v).mirror, 0.5f);  // Fresnel mirror renders as illum 3
    v.illum = 7;
    EXPECT_EQ(material_from_mtl(v).mirror, 0.0f);
    EXPECT_EQ(material_from_mtl(v).transmission, 1.0f);
    v.illum = 2;
    EXPECT_EQ(material_from_mtl(v).mirror, 0.0f);
    EXPECT_EQ(material_from_mtl(v).transmission, 0.0f);
    v.ns = 0.0f;
    EXPECT_EQ(material_from_mtl(v).shininess, 1.0f);  // never pow(x, 0)
}

TEST(ObjScene, ReadsTheMtlFileKeyByKey) {
    test::ScratchDir dir;
    dir.write("m.mtl",
              "newmtl a\nKd 0.1 0.2 0.3\nKs 0.4 0.4 0.4\nNs 50\nNi 1.4\nd 0.6\nKe 1 2 3\n"
              "newmtl b\nTr 0.3\nillum 3\n"
              "newmtl c\nillum 5\nKs 0.2 0.2 0.2\n"
              "newmtl d\nillum 7\nNi 1.7\n");
    const std::string path = dir.write(
        "m.obj",
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
        "f 1 2 3\nusemtl a\nf 2 4 3\nusemtl b\nf 1 2 4\nusemtl c\nf 1 4 3\nusemtl d\nf 1 2 3\n");
    const FrameScene s = load_obj_scene(path);
    ASSERT_EQ(s.triangles.size(), 5u);
    ASSERT_EQ(s.materials.size(), 5u);  // a, b, c, d, then the default for the first face
    EXPECT_EQ(s.material_ids, (std::vector<std::uint32_t>{4, 0, 1, 2, 3}));
    const Material& a = s.materials[0];
    EXPECT_EQ(a.name, "a");
    EXPECT_EQ(a.base_color, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(a.specular, 0.4f);
    EXPECT_EQ(a.shininess, 50.0f);
    EXPECT_FLOAT_EQ(a.ior, 1.4f);
    EXPECT_FLOAT_EQ(a.transmission, 0.4f);
    EXPECT_EQ(a.emission, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_FLOAT_EQ(s.materials[1].transmission, 0.3f);  // Tr = 1 - d
    EXPECT_EQ(s.materials[1].mirror, 1.0f);
    EXPECT_FLOAT_EQ(s.materials[2].mirror, 0.2f);
    EXPECT_EQ(s.materials[3].transmission, 1.0f);
    EXPECT_FLOAT_EQ(s.materials[3].ior, 1.7f);
    EXPECT_EQ(s.materials[4].name, "default");
    EXPECT_TRUE(s.normals.empty());  // no vn
}

TEST(ObjScene, VertexNormalsWhenTheFileHasThem) {
    test::ScratchDir dir;
    const std::string path = dir.write(
        "n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nvn 1 0 0\nf 1//1 2//2 3//1\nf 1 3 2\n");
    const FrameScene s = load_obj_scene(path);
    ASSERT_EQ(s.normals.size(), 6u);
    EXPECT_EQ(s.normals[0], glm::vec3(0, 0, 1));  // normalised
    EXPECT_EQ(s.normals[1], glm::vec3(1, 0, 0));
    // The second face has no vn: its geometric normal (wound 1 3 2, so -z).
    for (int k = 3; k < 6; ++k) EXPECT_EQ(s.normals[k], glm::vec3(0, 0, -1));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
}

TEST(ObjScene, MissingMtlIsAWarningAndFacesUseTheDefault) {
    test::ScratchDir dir;
    const std::string path =
        dir.write("x.obj", "mtllib nope.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::vector<std::string> warnings;
    const FrameScene s = load_obj_scene(path, &warnings);
    EXPECT_FALSE(warnings.empty());
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.material_ids, std::vector<std::uint32_t>{0});
}

TEST(ObjScene, SingleObjFileOpensWithItsMaterials) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {3}, test::padded_frame_name);
    std::vector<std::string> warnings;
    const auto seq = open_sequence((dir.path() / "frame_0003.obj").string(), {}, &warnings);
    EXPECT_EQ(seq->duration_s(), 0.0);
    const FrameScene s = seq->evaluate(5.0);
    EXPECT_EQ(s.triangles.size(), 8u);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[1].transmission, 1.0f);
    EXPECT_EQ(s.normals.size(), 24u);
    EXPECT_TRUE(s.camera.has_value());
    EXPECT_EQ(s.lights.size(), 1u);
    EXPECT_TRUE(warnings.empty());
}

// ---- Sequences ------------------------------------------------------------------------------

TEST(ObjSequence, FrameFAtTimeFOverFpsShowsFileF) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {0, 1, 2, 3}, test::padded_frame_name);
    for (const std::string name : {"frame_%04d.obj", "frame_####.obj"}) {
        ObjSequenceOptions o;
        o.fps = 30.0;
        const ObjSequence seq((dir.path() / name).string(), o);
        EXPECT_EQ(seq.file_indices(), (std::vector<long long>{0, 1, 2, 3}));
        EXPECT_DOUBLE_EQ(seq.duration_s(), 4.0 / 30.0);
        for (int f = 0; f < 4; ++f) {
            const FrameScene s = seq.evaluate(f / 30.0);
            // Frame f slides by 0.25 f and raises the centre vertex by 0.125 f.
            EXPECT_FLOAT_EQ(s.triangles[0].v0.x, 0.25f * f) << name << " frame " << f;
            float top = 0.0f;
            for (const Triangle& t : s.triangles) top = std::max({top, t.v0.y, t.v1.y, t.v2.y});
            EXPECT_FLOAT_EQ(top, 0.125f * f);
            EXPECT_EQ(s.material_ids, (std::vector<std::uint32_t>{0, 0, 0, 0, 1, 1, 1, 1}));
            EXPECT_EQ(s.normals.size(), 24u);
            ASSERT_EQ(s.materials.size(), 2u);
            EXPECT_EQ(s.materials[0].name, "plastic");
            EXPECT_EQ(s.materials[1].transmission, 1.0f);
            EXPECT_EQ(s.lights.size(), 1u);
        }
        // The camera frames the first file and stays.
        EXPECT_EQ(seq.evaluate(0.0).camera->position, seq.evaluate(3 / 30.0).camera->position);
    }
}

TEST(ObjSequence, OpenSequenceDispatchesPatternsWithTheJobsFps) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {0, 1, 2}, test::padded_frame_name);
    SequenceOptions options;
    options.fps = 10.0;
    const auto seq = open_sequence((dir.path() / "frame_%04d.obj").string(), options);
    ASSERT_NE(dynamic_cast<const ObjSequence*>(seq.get()), nullptr);
    EXPECT_DOUBLE_EQ(seq->duration_s(), 0.3);
    EXPECT_FLOAT_EQ(seq->evaluate(0.2).triangles[0].v0.x, 0.5f);
    EXPECT_NE(seq->description().find("OBJ sequence, files 0..2"), std::string::npos);
    // Bad patterns and empty matches name the pattern.
    const std::string bad = (dir.path() / "frame_%s.obj").string();
    EXPECT_EQ(test::error_text([&] { open_sequence(bad); }).rfind(bad + ": bad frame pattern", 0),
              0u);
    const std::string none = (dir.path() / "other_%04d.obj").string();
    EXPECT_EQ(test::error_text([&] { open_sequence(none); }),
              none + ": no file matches the frame pattern (e.g. " +
                  (dir.path() / "other_0000.obj").string() + ", " +
                  (dir.path() / "other_0001.obj").string() + ")");
    const std::string no_folder = (dir.path() / "nowhere" / "f_%04d.obj").string();
    EXPECT_NE(test::error_text([&] { open_sequence(no_folder); }).find("no such folder"),
              std::string::npos);
}

TEST(ObjSequence, MissingFrameIsAnErrorNamingTheFile) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {1, 2, 4}, test::padded_frame_name);
    const std::string pattern = (dir.path() / "frame_%04d.obj").string();
    std::vector<std::string> warnings;
    const ObjSequence seq(pattern, {}, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("1 frame(s) between files 1 and 4 have no file (3)"),
              std::string::npos)
        << warnings[0];
    const std::string missing = (dir.path() / "frame_0003.obj").string();
    EXPECT_EQ(
        test::error_text([&] { seq.evaluate(3 / 24.0); }).rfind(missing + ": no such file", 0), 0u);
    // Before the first file: the error says where the files start.
    EXPECT_NE(test::error_text([&] { seq.evaluate(0.0); }).find("set frames.start: 1"),
              std::string::npos);
    EXPECT_NE(test::error_text([&] { seq.evaluate(0.0); }).find("frame_0000.obj"),
              std::string::npos);
    // After the last file.
    EXPECT_NE(
        test::error_text([&] { seq.evaluate(5 / 24.0); }).find("frame_0005.obj: no such file"),
        std::string::npos);
    // Frames with files still render, before and after the failure.
    EXPECT_FLOAT_EQ(seq.evaluate(4 / 24.0).triangles[0].v0.x, 1.0f);
}

TEST(ObjSequence, HoldReusesThePreviousFile) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {1, 2, 5}, test::padded_frame_name);
    ObjSequenceOptions o;
    o.missing = MissingFrames::hold;
    std::vector<std::string> warnings;
    const ObjSequence seq((dir.path() / "frame_####.obj").string(), o, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("(3-4): they show the nearest earlier file (frames.missing: hold)"),
              std::string::npos)
        << warnings[0];
    EXPECT_NE(seq.description().find("2 missing (held)"), std::string::npos);
    EXPECT_EQ(seq.file_for_frame(3), 2);
    EXPECT_EQ(seq.file_for_frame(4), 2);
    EXPECT_EQ(seq.file_for_frame(9), 5);
    EXPECT_EQ(seq.file_for_frame(0), -1);
    const FrameScene two = seq.evaluate(2 / 24.0);
    EXPECT_TRUE(same_scene(seq.evaluate(3 / 24.0), two));
    EXPECT_TRUE(same_scene(seq.evaluate(4 / 24.0), two));
    EXPECT_FLOAT_EQ(seq.evaluate(5 / 24.0).triangles[0].v0.x, 1.25f);
    EXPECT_FLOAT_EQ(seq.evaluate(7 / 24.0).triangles[0].v0.x, 1.25f);  // past the end: the last
    // Nothing earlier than the first file to hold.
    EXPECT_NE(test::error_text([&] { seq.evaluate(0.0); }).find("set frames.start: 1"),
              std::string::npos);
}

TEST(ObjSequence, PrefetchGivesTheSameFramesAsSequentialLoading) {
    test::ScratchDir dir;
    std::vector<int> files;
    for (int f = 0; f < 12; ++f)
        if (f != 6) files.push_back(f);
    test::write_obj_sequence(dir.path(), files, test::padded_frame_name);
    const std::string pattern = (dir.path() / "frame_%04d.obj").string();
    ObjSequenceOptions sequential, prefetching;
    sequential.prefetch = false;
    sequential.missing = prefetching.missing = MissingFrames::hold;
    const ObjSequence a(pattern, sequential), b(pattern, prefetching);
    // In order, with a step, backwards and repeated: the prefetch guesses wrong on some.
    for (const int f : {0, 1, 2, 3, 5, 7, 9, 11, 4, 4, 6, 8, 10, 0, 11}) {
        const FrameScene sa = a.evaluate(f / 24.0), sb = b.evaluate(f / 24.0);
        EXPECT_TRUE(same_scene(sa, sb)) << "frame " << f;
        EXPECT_EQ(sa.camera->position, sb.camera->position);
    }
}

TEST(ObjSequence, PrefetchedLoadErrorsSurfaceOnTheirOwnFrame) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {0, 1, 2, 3}, test::padded_frame_name);
    // Frame 2 is broken: a face index out of range.
    dir.write("frame_0002.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    const ObjSequence seq((dir.path() / "frame_%04d.obj").string(), {});
    EXPECT_NO_THROW(seq.evaluate(0.0));
    EXPECT_NO_THROW(seq.evaluate(1 / 24.0));  // starts prefetching file 2
    const std::string e = test::error_text([&] { seq.evaluate(2 / 24.0); });
    EXPECT_EQ(e.rfind((dir.path() / "frame_0002.obj").string() + ":4: face vertex index 9", 0), 0u)
        << e;
    EXPECT_FLOAT_EQ(seq.evaluate(3 / 24.0).triangles[0].v0.x, 0.75f);
    // A broken file that was prefetched but never asked for raises nothing.
    const ObjSequence other((dir.path() / "frame_%04d.obj").string(), {});
    EXPECT_NO_THROW(other.evaluate(1 / 24.0));
    EXPECT_NO_THROW(other.evaluate(3 / 24.0));
}

TEST(ObjSequence, BrokenFirstFileFailsWhenOpened) {
    test::ScratchDir dir;
    dir.write("s_1.obj", "v 0 0 0\n");
    const std::string pattern = (dir.path() / "s_%d.obj").string();
    EXPECT_NE(
        test::error_text([&] { const ObjSequence seq(pattern, {}); }).find("s_1.obj: no triangles"),
        std::string::npos);
}

}  // namespace
}  // namespace reel
