// The scene loader and the OBJ reader: valid files give the right values, and every malformed
// file is rejected at the exact line and column of the problem with a message that says what to fix.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "sim/scene/loader.h"
#include "sim/scene/obj.h"

namespace fs = std::filesystem;
using namespace rg1::scene;

namespace {

const std::string kScenes = std::string(RG1_SOURCE_DIR) + "/tests/scenes";
const std::string kBad = kScenes + "/bad/";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Loads a file from tests/scenes/bad/ and checks where and why it fails.
void expect_error(const std::string& name, int line, int column, const std::string& phrase,
                  const std::string& in_file = "") {
  SCOPED_TRACE(name);
  const std::string path = kBad + name;
  ASSERT_TRUE(fs::exists(path)) << path;
  try {
    load_scene(path);
    FAIL() << "loaded without an error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), in_file.empty() ? path : in_file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(phrase), std::string::npos) << "message: " << e.message();
  }
}

Scene parse(const std::string& text) { return parse_scene(text, "test.json", ""); }

// Parses and expects a SceneError; returns it for further checks.
SceneError parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without an error:\n" << text;
  return SceneError(SourcePos{}, "");
}

SceneError obj_error(const std::string& text, bool allow_nonfinite = false) {
  try {
    parse_obj(text, "test.obj", allow_nonfinite);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without an error:\n" << text;
  return SceneError(SourcePos{}, "");
}

bool has(const SceneError& e, const std::string& phrase) {
  return e.message().find(phrase) != std::string::npos;
}

const char* kCube = R"("objects": [ { "mesh": { "builtin": "cube" } } ])";

}  // namespace

// ---- error format --------------------------------------------------------------------------

TEST(SceneLoader, WhatIsGccStyle) {
  const SceneError e = parse_error("{\n  \"frames\": 0,\n" + std::string(kCube) + "\n}\n");
  EXPECT_EQ(std::string(e.what()), "test.json:2:13: error: " + e.message());
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 13);
}

TEST(SceneLoader, MissingSceneFileHasLineZero) {
  try {
    load_scene(kBad + "no_such_scene.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("no_such_scene.json: error: cannot open scene file"),
              std::string::npos)
        << e.what();
  }
}

// ---- syntax --------------------------------------------------------------------------------

TEST(SceneLoader, SyntaxMissingComma) {
  expect_error("syntax_missing_comma.json", 2, 30,
               "expected ',' or '}' after the value of 'width', got '\"'; is a ',' missing before the next key?");
}
TEST(SceneLoader, SyntaxTrailingComma) {
  expect_error("syntax_trailing_comma.json", 4, 1, "trailing comma");
}
TEST(SceneLoader, SyntaxComment) { expect_error("syntax_comment.json", 2, 3, "comments are not allowed"); }
TEST(SceneLoader, SyntaxUnterminatedString) {
  expect_error("syntax_unterminated_string.json", 2, 57, "string not closed");
}
TEST(SceneLoader, SyntaxBareNan) {
  expect_error("syntax_bare_nan.json", 3, 50, "write non-finite numbers as the strings");
}
TEST(SceneLoader, SyntaxTruncated) { expect_error("syntax_truncated.json", 3, 1, "unexpected end of file"); }
TEST(SceneLoader, SyntaxSingleQuotes) { expect_error("syntax_single_quotes.json", 2, 18, "double quotes"); }
TEST(SceneLoader, DuplicateKey) {
  expect_error("duplicate_key.json", 4, 3, "duplicate key 'frames' (first at line 2, column 3)");
}
TEST(SceneLoader, TopLevelNotAnObject) { expect_error("not_an_object.json", 2, 3, "a scene file is a JSON object"); }

TEST(SceneLoader, SyntaxDetails) {
  EXPECT_TRUE(has(parse_error("{\"frames\": 01}"), "leading zeros"));
  EXPECT_TRUE(has(parse_error("{\"frames\": .5}"), "digit before the '.'"));
  EXPECT_TRUE(has(parse_error("{\"frames\": 1.}"), "digit after the decimal point"));
  EXPECT_TRUE(has(parse_error("{\"frames\": +1}"), "cannot start with '+'"));
  EXPECT_TRUE(has(parse_error("{\"frames\": -Infinity}"), "\"-inf\""));
  EXPECT_TRUE(has(parse_error("{\"a\": \"\\q\"}"), "invalid escape"));
  EXPECT_TRUE(has(parse_error("{\"a\": True}"), "lowercase"));
  EXPECT_TRUE(has(parse_error("{\"a\": [1 2]}"), "after an array element, got '2'; is a ',' missing?"));
  EXPECT_TRUE(has(parse_error("{} {}"), "after the end of the top-level value"));
  EXPECT_TRUE(has(parse_error(""), "the file is empty"));
  EXPECT_TRUE(has(parse_error(std::string(300, '[')), "nesting deeper"));
  const SceneError e = parse_error("{\n\t\"a\" = 1}");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 6);  // a tab counts as one column
}

TEST(SceneLoader, StringEscapesDecode) {
  const Scene s = parse(R"({"objects": [{"name": "a\"b\\c\u00e9\ud83d\ude00", "mesh": {"builtin": "cube"}}]})");
  EXPECT_EQ(s.objects[0].name, "a\"b\\c\xC3\xA9\xF0\x9F\x98\x80");
}

TEST(SceneLoader, ColumnsCountCharactersNotBytes) {
  expect_error("utf8_column.json", 2, 99, "objects[0].material.diffuse: expected an array of 3 numbers");
}

TEST(SceneLoader, ByteOrderMarkIsSkipped) {
  const Scene s = parse("\xEF\xBB\xBF{" + std::string(kCube) + "}");
  EXPECT_EQ(s.objects.size(), 1u);
  const SceneError e = parse_error("\xEF\xBB\xBF{\"frames\": 0, " + std::string(kCube) + "}");
  EXPECT_EQ(e.column(), 12);
}

// Every prefix of a valid file is invalid; each must fail cleanly with a position inside it.
TEST(SceneLoader, EveryTruncationIsAPositionedError) {
  const std::string text = read_text(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  ASSERT_GT(text.size(), 100u);
  int lines = 1;
  for (char c : text) lines += c == '\n';
  for (size_t n = 0; n + 1 < text.size(); ++n) {
    try {
      parse_scene(text.substr(0, n), "demo.json", std::string(RG1_SOURCE_DIR) + "/scenes");
      ADD_FAILURE() << "prefix of " << n << " bytes parsed";
    } catch (const SceneError& e) {
      ASSERT_GE(e.line(), 1) << n;
      ASSERT_LE(e.line(), lines) << n;
      ASSERT_GE(e.column(), 1) << n;
    }
  }
}

// ---- types ---------------------------------------------------------------------------------

TEST(SceneLoader, WrongTypeDiffuse) {
  expect_error("wrong_type_diffuse.json", 5, 60,
               "objects[1].material.diffuse: expected an array of 3 numbers, got the string \"red\"");
}
TEST(SceneLoader, WrongLengthVec3) {
  expect_error("wrong_length_vec3.json", 2, 22, "camera.eye: expected an array of 3 numbers, got an array of 2");
}
TEST(SceneLoader, WrongTypeBool) {
  expect_error("wrong_type_bool.json", 2, 28, "state.depth_test: expected true or false");
}
TEST(SceneLoader, WrongTypeVectorElement) {
  expect_error("wrong_type_vec_element.json", 3, 50,
               "objects[0].transform.translate[1]: expected a number, got the string \"2\"");
}

// ---- unknown keys --------------------------------------------------------------------------

TEST(SceneLoader, UnknownKeyListsValidKeys) {
  expect_error("unknown_key_material.json", 3, 54,
               "unknown key 'colour' in objects[0].material (valid keys: emissive, ambient, diffuse, "
               "specular, shininess)");
}
TEST(SceneLoader, UnknownKeySuggestsCloseOne) {
  const SceneError e = parse_error("{\"fog\": {\"mode\": \"exp\", \"colour\": [1, 1, 1]}, " + std::string(kCube) + "}");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 25);
  EXPECT_TRUE(has(e, "unknown key 'colour' in fog; did you mean 'color'? (valid keys: mode, start,")) << e.what();
  EXPECT_FALSE(has(parse_error("{\"fog\": {\"zzzzzz\": 1}, " + std::string(kCube) + "}"), "did you mean"));
}
TEST(SceneLoader, UnknownTopLevelKeySuggests) {
  expect_error("unknown_key_top.json", 3, 3, "unknown key 'lightz' at the top level; did you mean 'lights'?");
}
TEST(SceneLoader, UnderscoreKeysAreComments) {
  const Scene s = parse(R"({"_note": [1, "x"], "objects": [{"_why": 1, "mesh": {"builtin": "cube", "_c": 0}}]})");
  EXPECT_EQ(s.objects.size(), 1u);
}

// ---- files ---------------------------------------------------------------------------------

TEST(SceneLoader, MissingObjFileAtItsPath) {
  expect_error("missing_obj_file.json", 4, 24, "cannot open OBJ file 'meshes/does_not_exist.obj'");
}
TEST(SceneLoader, ObjErrorPointsIntoTheObjWithANote) {
  const std::string obj = (fs::path(kBad) / "meshes/broken.obj").string();
  expect_error("obj_syntax_error.json", 4, 5, "expected a number, got '1.x'", obj);
  try {
    load_scene(kBad + "obj_syntax_error.json");
  } catch (const SceneError& e) {
    ASSERT_TRUE(e.has_note());
    EXPECT_EQ(e.note_where().file, kBad + "obj_syntax_error.json");
    EXPECT_EQ(e.note_where().line, 2);
    EXPECT_EQ(e.note_where().column, 42);
    EXPECT_NE(std::string(e.what()).find("\n" + kBad + "obj_syntax_error.json:2:42: note: "),
              std::string::npos)
        << e.what();
  }
}
TEST(SceneLoader, ObjWithoutFaces) { expect_error("obj_no_faces.json", 2, 35, "has no faces"); }

// ---- non-finite numbers --------------------------------------------------------------------

TEST(SceneLoader, NonFiniteRejectedWithoutOptIn) {
  expect_error("nan_without_optin.json", 3, 50,
               "non-finite value 'nan' in objects[0].transform.translate[1]; set \"allow_nonfinite\": "
               "true at top level");
}
TEST(SceneLoader, NonFiniteNeverInViewport) {
  expect_error("inf_in_viewport.json", 3, 26, "viewport.width: must be a finite integer, got 'inf'");
}
TEST(SceneLoader, NonFiniteNeverInNearPlane) {
  expect_error("nan_in_near.json", 3, 23, "camera.near: must be a finite number, got 'nan'");
}
TEST(SceneLoader, NonFiniteMisspelled) {
  expect_error("nan_misspelled.json", 3, 27, "spelled exactly \"nan\", \"inf\" or \"-inf\"");
}
TEST(SceneLoader, NonFiniteNumberOverflow) { expect_error("number_overflow.json", 3, 45, "does not fit a double"); }

TEST(SceneLoader, NonFinitePassesWithOptIn) {
  const Scene s = load_scene(kScenes + "/good/nonfinite.json");
  EXPECT_TRUE(s.allow_nonfinite);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_TRUE(std::isnan(s.meshes[0].positions[1].x));
  EXPECT_EQ(s.meshes[0].positions[2].y, INFINITY);
  EXPECT_EQ(s.objects[0].transform.translate.x, -INFINITY);
  EXPECT_TRUE(std::isnan(s.objects[0].material.diffuse.r));
  EXPECT_EQ(s.objects[0].material.shininess, INFINITY);
  EXPECT_TRUE(std::isnan(s.camera.fov_y_deg));
  EXPECT_TRUE(std::isnan(s.lights[0].direction.y));
}

TEST(SceneLoader, NonFiniteInsideObjNeedsOptIn) {
  EXPECT_TRUE(has(obj_error("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "allow_nonfinite"));
  const Mesh m = parse_obj("v 0 0 0\nv nan 0 0\nv 0 inf 0\nf 1 2 3\n", "x.obj", true);
  EXPECT_TRUE(std::isnan(m.positions[1].x));
  EXPECT_EQ(m.positions[2].y, INFINITY);
}

// ---- values --------------------------------------------------------------------------------

TEST(SceneLoader, NegativeWidth) { expect_error("negative_width.json", 2, 26, "viewport.width: must be from 1 to 2048, got -640"); }
TEST(SceneLoader, ZeroHeight) { expect_error("zero_height.json", 3, 27, "viewport.height: must be from 1 to 2048, got 0"); }
TEST(SceneLoader, FractionalFrames) { expect_error("fractional_frames.json", 3, 13, "frames: expected an integer, got 2.5"); }
TEST(SceneLoader, NearZero) { expect_error("near_zero.json", 2, 23, "camera.near: the near plane distance must be > 0"); }
TEST(SceneLoader, FarNotBeyondNear) {
  expect_error("far_not_beyond_near.json", 4, 12, "camera.far (5) must be greater than camera.near (5)");
}
TEST(SceneLoader, FarDefaultBelowNearPointsAtNear) {
  const SceneError e = parse_error("{\"camera\": {\"near\": 500}, " + std::string(kCube) + "}");
  EXPECT_EQ(e.column(), 21);
  EXPECT_TRUE(has(e, "camera.far (100, the default) must be greater than camera.near (500)")) << e.what();
}
TEST(SceneLoader, FovOutOfRange) { expect_error("fov_out_of_range.json", 2, 28, "between 0 and 180 degrees"); }
TEST(SceneLoader, EyeEqualsTarget) { expect_error("eye_equals_target.json", 2, 43, "camera.target equals camera.eye"); }
TEST(SceneLoader, UpParallelToViewDirection) {
  const SceneError e = parse_error(
      "{\"camera\": {\"eye\": [0, 5, 0], \"target\": [0, 0, 0], \"up\": [0, 2, 0]}, " + std::string(kCube) + "}");
  EXPECT_EQ(e.column(), 58);
  EXPECT_TRUE(has(e, "camera.up is zero or parallel")) << e.what();
}
TEST(SceneLoader, BadEnumListsAllowedValues) {
  expect_error("bad_enum_cull.json", 2, 44,
               "state.cull: unknown value \"sideways\" (allowed: \"none\", \"back\", \"front\")");
}
TEST(SceneLoader, BadEnumSuggests) {
  expect_error("bad_enum_light_type.json", 3, 25, "unknown value \"pointt\"; did you mean \"point\"?");
}
TEST(SceneLoader, BadBuiltin) {
  expect_error("bad_builtin.json", 2, 39, "(allowed: \"cube\", \"sphere\", \"plane\")");
}
TEST(SceneLoader, MeshIndexOutOfRange) {
  expect_error("mesh_index_out_of_range.json", 5, 15,
               "objects[1].mesh: mesh index 2 is out of range; the \"meshes\" list has 2 entries (0..1)");
}
TEST(SceneLoader, UnknownMeshName) {
  expect_error("unknown_mesh_name.json", 3, 26, "no mesh named 'bal' in \"meshes\"; did you mean 'ball'?");
}
TEST(SceneLoader, MeshOfTwoKinds) { expect_error("mesh_two_kinds.json", 2, 47, "\"obj\" cannot be combined with \"builtin\""); }
TEST(SceneLoader, MeshOfNoKind) { expect_error("mesh_no_kind.json", 2, 26, "a mesh needs one of \"builtin\""); }
TEST(SceneLoader, ObjectWithoutMesh) { expect_error("object_without_mesh.json", 2, 16, "objects[0]: no \"mesh\""); }
TEST(SceneLoader, SphereTooFewSegments) {
  expect_error("sphere_too_few_segments.json", 2, 61, "objects[0].mesh.segments: must be from 3 to 1024, got 2");
}
TEST(SceneLoader, KeyOfAnotherBuiltin) {
  expect_error("cube_with_segments.json", 2, 47, "unknown key 'segments' in objects[0].mesh (valid keys: builtin)");
}
TEST(SceneLoader, TooManyLights) { expect_error("too_many_lights.json", 12, 5, "lights[8]: too many lights"); }
TEST(SceneLoader, IndexOutOfRange) {
  expect_error("index_out_of_range.json", 4, 23,
               "objects[0].mesh.indices[2]: index 3 is out of range; the mesh has 3 positions (0..2)");
}
TEST(SceneLoader, NegativeIndex) {
  expect_error("negative_index.json", 4, 20, "objects[0].mesh.indices[1]: index -1 is negative; inline indices count from 0");
}
TEST(SceneLoader, IndicesNotMultipleOfThree) {
  expect_error("indices_not_multiple_of_3.json", 4, 16, "has 5 entries, not a multiple of 3");
}
TEST(SceneLoader, NormalsCountMismatch) {
  expect_error("normals_count_mismatch.json", 4, 16, "has 2 normals but there are 3 positions");
}
TEST(SceneLoader, JitterOutOfRange) {
  expect_error("jitter_out_of_range.json", 2, 61, "state.jitter[2][1]: jitter offsets are in 1/16 pixel from 0 to 15, got 16");
}
TEST(SceneLoader, JitterTooMany) { expect_error("jitter_too_many.json", 3, 15, "needs 1 to 16 sample offsets, got 17"); }
TEST(SceneLoader, RandomAaNeedsJitter) {
  expect_error("random_aa_without_jitter.json", 2, 20, "state.aa: \"random\" needs \"jitter\"");
}
TEST(SceneLoader, NoObjects) { expect_error("no_objects.json", 1, 1, "the scene has no \"objects\""); }
TEST(SceneLoader, EmptyObjects) { expect_error("empty_objects.json", 2, 14, "needs at least one object"); }
TEST(SceneLoader, MatrixWithTranslate) {
  expect_error("matrix_with_translate.json", 4, 33, "\"matrix\" cannot be combined with \"translate\"");
}
TEST(SceneLoader, MatrixWrongSize) { expect_error("matrix_wrong_size.json", 3, 43, "expected an array of 16 numbers"); }
TEST(SceneLoader, ClearDepthOutOfRange) { expect_error("clear_depth_out_of_range.json", 2, 29, "must be from 0 (near) to 1 (far)"); }

// A bad file that nobody tests, or one that loads, would be a hole in the list above.
TEST(SceneLoader, EveryBadSceneIsRejected) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    try {
      load_scene(entry.path().string());
      ADD_FAILURE() << "loaded";
    } catch (const SceneError& e) {
      EXPECT_GE(e.line(), 1) << e.what();
      EXPECT_GE(e.column(), 1) << e.what();
    }
  }
  EXPECT_GE(files, 50);
}

// ---- valid scenes --------------------------------------------------------------------------

TEST(SceneLoader, MinimalSceneHasTheDefaults) {
  const Scene s = parse("{" + std::string(kCube) + "}");
  const Scene d;
  EXPECT_EQ(s.path, "test.json");
  EXPECT_EQ(s.viewport.width, d.viewport.width);
  EXPECT_EQ(s.viewport.height, d.viewport.height);
  EXPECT_EQ(s.camera.eye, d.camera.eye);
  EXPECT_EQ(s.camera.fov_y_deg, d.camera.fov_y_deg);
  EXPECT_EQ(s.camera.near_plane, d.camera.near_plane);
  EXPECT_EQ(s.camera.far_plane, d.camera.far_plane);
  EXPECT_EQ(s.global_ambient, d.global_ambient);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(s.fog.mode, FogMode::Off);
  EXPECT_EQ(s.state.cull, d.state.cull);
  EXPECT_EQ(s.state.depth_func, d.state.depth_func);
  EXPECT_EQ(s.frames, 1);
  EXPECT_FALSE(s.allow_nonfinite);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "object0");
  EXPECT_EQ(s.objects[0].material.diffuse, Material().diffuse);
  EXPECT_FALSE(s.objects[0].transform.has_matrix);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].name, "cube");
  EXPECT_EQ(s.meshes[0].positions.size(), 24u);
}

TEST(SceneLoader, AllKeysRead) {
  const Scene s = load_scene(kScenes + "/good/all_keys.json");
  EXPECT_EQ(s.viewport.width, 320);
  EXPECT_EQ(s.viewport.height, 200);
  EXPECT_EQ(s.camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.camera.target, glm::dvec3(0, 0.5, -1));
  EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
  EXPECT_EQ(s.camera.fov_y_deg, 50.0);
  EXPECT_TRUE(s.camera.orthographic);
  EXPECT_EQ(s.camera.ortho_height, 4.5);
  EXPECT_EQ(s.camera.near_plane, 0.25);
  EXPECT_EQ(s.camera.far_plane, 40.0);
  EXPECT_EQ(s.global_ambient, glm::dvec3(0.1, 0.2, 0.3));

  ASSERT_EQ(s.meshes.size(), 4u);  // three listed, then the third object's inline cube
  EXPECT_EQ(s.meshes[0].name, "sphere");
  EXPECT_EQ(s.meshes[0].positions.size(), 2u + 3u * 8u);
  EXPECT_EQ(s.meshes[1].name, "plane");
  EXPECT_EQ(s.meshes[1].positions.size(), 16u);
  EXPECT_EQ(s.meshes[2].name, "meshes/quad.obj");
  EXPECT_EQ(s.meshes[2].indices.size(), 6u);
  EXPECT_EQ(s.meshes[3].name, "cube");

  ASSERT_EQ(s.objects.size(), 4u);
  const Object& a = s.objects[0];
  EXPECT_EQ(a.name, "first");
  EXPECT_EQ(a.mesh, 0u);
  EXPECT_EQ(a.transform.translate, glm::dvec3(1, 2, 3));
  EXPECT_EQ(a.transform.rotate_deg, glm::dvec3(10, 20, 30));
  EXPECT_EQ(a.transform.scale, glm::dvec3(2, 3, 4));
  EXPECT_EQ(a.transform.spin_deg_per_frame, glm::dvec3(0, 5, 0));
  EXPECT_EQ(a.material.emissive, glm::dvec3(0.01, 0.02, 0.03));
  EXPECT_EQ(a.material.ambient, glm::dvec3(0.4, 0.5, 0.6));
  EXPECT_EQ(a.material.diffuse, glm::dvec3(0.7, 0.8, 0.9));
  EXPECT_EQ(a.material.specular, glm::dvec3(0.25, 0.5, 0.75));
  EXPECT_EQ(a.material.shininess, 12.5);
  const Object& b = s.objects[1];
  EXPECT_EQ(b.name, "object1");
  EXPECT_EQ(b.mesh, 1u);
  ASSERT_TRUE(b.transform.has_matrix);
  // Written row by row; GLM indexes [column][row], so the translation is column 3.
  EXPECT_EQ(b.transform.matrix[3], glm::dvec4(5, 6, 7, 1));
  EXPECT_EQ(b.transform.matrix[0], glm::dvec4(1, 0, 0, 0));
  EXPECT_EQ(s.objects[2].mesh, 3u);
  EXPECT_EQ(s.objects[2].transform.scale, glm::dvec3(2.5));
  EXPECT_EQ(s.objects[3].mesh, 2u);

  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  EXPECT_EQ(s.lights[0].direction, glm::dvec3(0, -1, 0));
  const Light& spot = s.lights[1];
  EXPECT_EQ(spot.type, LightType::Spot);
  EXPECT_EQ(spot.position, glm::dvec3(1, 5, 2));
  EXPECT_EQ(spot.direction, glm::dvec3(0, -1, 0.5));
  EXPECT_EQ(spot.diffuse, glm::dvec3(0.5, 0.6, 0.7));
  EXPECT_EQ(spot.specular, glm::dvec3(0.2, 0.3, 0.4));
  EXPECT_EQ(spot.range, 25.0);
  EXPECT_EQ(spot.att0, 1.0);
  EXPECT_EQ(spot.att1, 0.5);
  EXPECT_EQ(spot.att2, 0.25);
  EXPECT_EQ(spot.spot_falloff, 8.0);
  EXPECT_EQ(s.lights[2].type, LightType::Point);

  EXPECT_EQ(s.fog.mode, FogMode::Exp2);
  EXPECT_EQ(s.fog.start, 2.0);
  EXPECT_EQ(s.fog.end, 30.0);
  EXPECT_EQ(s.fog.density, 0.05);
  EXPECT_EQ(s.fog.color, glm::dvec3(0.6, 0.7, 0.8));
  EXPECT_TRUE(s.fog.per_pixel);
  EXPECT_TRUE(s.fog.radial);

  const RenderState& st = s.state;
  EXPECT_EQ(st.shading, Shading::Flat);
  EXPECT_EQ(st.cull, CullMode::Front);
  EXPECT_FALSE(st.depth_test);
  EXPECT_FALSE(st.depth_write);
  EXPECT_EQ(st.depth_func, DepthFunc::Greater);
  EXPECT_EQ(st.depth_format, DepthFormat::Z24);
  EXPECT_EQ(st.color_format, ColorFormat::RGB565);
  EXPECT_FALSE(st.dither);
  EXPECT_EQ(st.aa, AAMode::Random);
  ASSERT_EQ(st.jitter.size(), 3u);
  EXPECT_EQ(st.jitter[0], glm::ivec2(1, 2));
  EXPECT_EQ(st.jitter[1], glm::ivec2(15, 0));
  EXPECT_EQ(st.jitter[2], glm::ivec2(7, 9));
  EXPECT_FALSE(st.lighting);
  EXPECT_FALSE(st.specular_needs_ndotl);
  EXPECT_FALSE(st.local_viewer);
  EXPECT_EQ(st.clear_color, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(st.clear_depth, 0.5);
  EXPECT_EQ(st.swap_interval, 2);
  EXPECT_EQ(st.buffers, 3);
  EXPECT_EQ(s.frames, 7);
  EXPECT_FALSE(s.allow_nonfinite);
}

TEST(SceneLoader, EnumSpellings) {
  const char* funcs[] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
  const DepthFunc want[] = {DepthFunc::Never,   DepthFunc::Less,     DepthFunc::Equal,        DepthFunc::LessEqual,
                            DepthFunc::Greater, DepthFunc::NotEqual, DepthFunc::GreaterEqual, DepthFunc::Always};
  for (int i = 0; i < 8; ++i) {
    const Scene s = parse("{\"state\": {\"depth_func\": \"" + std::string(funcs[i]) + "\"}, " + kCube + "}");
    EXPECT_EQ(s.state.depth_func, want[i]) << funcs[i];
  }
  const char* aa[] = {"none", "grid2x2", "grid4x4", "rotated4", "quincunx"};
  const AAMode aa_want[] = {AAMode::None, AAMode::Grid2x2, AAMode::Grid4x4, AAMode::Rotated4, AAMode::Quincunx};
  for (int i = 0; i < 5; ++i) {
    const Scene s = parse("{\"state\": {\"aa\": \"" + std::string(aa[i]) + "\"}, " + kCube + "}");
    EXPECT_EQ(s.state.aa, aa_want[i]) << aa[i];
  }
  EXPECT_EQ(parse(std::string("{\"state\": {\"shading\": \"phong\", \"depth_format\": \"z32f\"}, ") + kCube + "}").state.shading,
            Shading::Phong);
  EXPECT_EQ(parse(std::string("{\"fog\": {\"mode\": \"linear\"}, ") + kCube + "}").fog.mode, FogMode::Linear);
  EXPECT_EQ(parse(std::string("{\"fog\": {\"mode\": \"exp\"}, ") + kCube + "}").fog.mode, FogMode::Exp);
}

TEST(SceneLoader, DemoScene) {
  const Scene s = load_scene(std::string(RG1_SOURCE_DIR) + "/scenes/demo.json");
  EXPECT_EQ(s.viewport.width, 640);
  EXPECT_EQ(s.viewport.height, 480);
  ASSERT_EQ(s.objects.size(), 3u);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  EXPECT_EQ(s.state.shading, Shading::Gouraud);
  EXPECT_EQ(s.state.cull, CullMode::Back);
  EXPECT_EQ(s.state.depth_format, DepthFormat::Z16);
  EXPECT_EQ(s.state.depth_func, DepthFunc::LessEqual);
  EXPECT_EQ(s.state.color_format, ColorFormat::RGBA8888);
  EXPECT_EQ(s.state.aa, AAMode::None);
  EXPECT_EQ(s.fog.mode, FogMode::Off);
  EXPECT_EQ(s.frames, 1);
  // The first chip has no specular unit.
  for (const Object& o : s.objects) EXPECT_EQ(o.material.specular, glm::dvec3(0.0)) << o.name;
}

TEST(SceneLoader, InlineMeshNormalsComputedWhenMissing) {
  // Two triangles of a unit square facing +z, plus an unused position.
  const Scene s = parse(R"({"objects": [{"mesh": {
      "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [5, 5, 5]],
      "indices": [0, 1, 2, 0, 2, 3]}}]})");
  const Mesh& m = s.meshes.at(0);
  EXPECT_EQ(m.name, "inline");
  ASSERT_EQ(m.normals.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.normals[static_cast<size_t>(i)], glm::dvec3(0, 0, 1)) << i;
  EXPECT_EQ(m.normals[4], glm::dvec3(0.0));  // used by no triangle: degenerate
}

TEST(SceneLoader, InlineMeshNormalsKeptWhenGiven) {
  const Scene s = parse(R"({"objects": [{"mesh": {
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "normals": [[0, 0, 2], [1, 0, 0], [0, 0, -1]],
      "indices": [0, 1, 2]}}]})");
  EXPECT_EQ(s.meshes[0].normals[0], glm::dvec3(0, 0, 2));  // as written; normalizing is the chip's job
  EXPECT_EQ(s.meshes[0].normals[2], glm::dvec3(0, 0, -1));
}

TEST(SceneLoader, DefaultMeshIsListedMeshZero) {
  const Scene s = parse(R"({"meshes": [{"builtin": "plane"}], "objects": [{"name": "a"}, {"mesh": 0}]})");
  EXPECT_EQ(s.objects[0].mesh, 0u);
  EXPECT_EQ(s.objects[1].mesh, 0u);
  EXPECT_EQ(s.meshes.size(), 1u);
}

TEST(SceneLoader, ObjPathRelativeToSceneFile) {
  const Scene s = parse_scene(R"({"objects": [{"mesh": {"obj": "meshes/quad.obj"}}]})", "x.json",
                              kScenes + "/good");
  EXPECT_EQ(s.meshes[0].positions.size(), 4u);
  EXPECT_THROW(parse_scene(R"({"objects": [{"mesh": {"obj": "meshes/quad.obj"}}]})", "x.json", kScenes),
               SceneError);
}

TEST(SceneLoader, ScaleAcceptsNumberOrVector) {
  EXPECT_EQ(parse(R"({"objects": [{"mesh": {"builtin": "cube"}, "transform": {"scale": 3}}]})").objects[0].transform.scale,
            glm::dvec3(3.0));
  const SceneError e = parse_error(R"({"objects": [{"mesh": {"builtin": "cube"}, "transform": {"scale": true}}]})");
  EXPECT_TRUE(has(e, "expected a number or an array of 3 numbers")) << e.what();
}

TEST(SceneLoader, DenormalsAndUnderflow) {
  const Scene s = parse(R"({"global_ambient": [1e-310, 1e-400, -1e-400], )" + std::string(kCube) + "}");
  EXPECT_EQ(s.global_ambient.x, 1e-310);
  EXPECT_EQ(s.global_ambient.y, 0.0);
  EXPECT_TRUE(std::signbit(s.global_ambient.z));
}

// ---- OBJ -----------------------------------------------------------------------------------

TEST(SceneLoader, ObjNegativeIndicesMatchPositive) {
  const std::string verts = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  const Mesh pos = parse_obj(verts + "f 1 2 3 4\n", "p.obj");
  const Mesh neg = parse_obj(verts + "f -4 -3 -2 -1\n", "n.obj");
  EXPECT_EQ(pos.positions, neg.positions);
  EXPECT_EQ(pos.indices, neg.indices);
  EXPECT_EQ(neg.positions[0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(neg.positions[3], glm::dvec3(0, 1, 0));
  // Relative to the vertices defined so far, not to the end of the file.
  const Mesh mid = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 9 9 9\n", "m.obj");
  EXPECT_EQ(mid.positions.size(), 3u);
  EXPECT_EQ(mid.positions[2], glm::dvec3(0, 1, 0));
}

TEST(SceneLoader, ObjFanTriangulation) {
  const Mesh m = parse_obj("v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n", "f.obj");
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  for (const glm::dvec3& n : m.normals) EXPECT_NEAR(glm::length(n - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
}

TEST(SceneLoader, ObjDeindexesPositionNormalPairs) {
  // A cube with 8 positions and 6 normals: every corner is a distinct (v, vn) pair, 24 in all.
  const std::string obj =
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "vn 0 0 -1\nvn 0 0 1\nvn -1 0 0\nvn 1 0 0\nvn 0 -1 0\nvn 0 1 0\n"
      "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 5//3 8//3 4//3\n"
      "f 2//4 3//4 7//4 6//4\nf 1//5 2//5 6//5 5//5\nf 4//6 8//6 7//6 3//6\n";
  const Mesh m = parse_obj(obj, "c.obj");
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.normals.size(), 24u);
  EXPECT_EQ(m.indices.size(), 36u);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 n = m.normals[m.indices[t]];
    EXPECT_EQ(n, m.normals[m.indices[t + 1]]);
    EXPECT_EQ(n, m.normals[m.indices[t + 2]]);
    EXPECT_DOUBLE_EQ(glm::dot(m.positions[m.indices[t]], n), 1.0);  // on the face the normal names
  }
}

TEST(SceneLoader, ObjSharedPairsAreShared) {
  const Mesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n", "s.obj");
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(SceneLoader, ObjCornerForms) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";
  for (const char* f : {"f 1 2 3\n", "f 1/1 2/2 3/3\n", "f 1//1 2//1 3//1\n", "f 1/1/1 2/2/1 3/3/1\n"}) {
    const Mesh m = parse_obj(v + f, "forms.obj");
    ASSERT_EQ(m.indices.size(), 3u) << f;
    EXPECT_EQ(m.normals[0], glm::dvec3(0, 0, 1)) << f;
  }
}

TEST(SceneLoader, ObjIgnoresGroupingAndComments) {
  const Mesh m = parse_obj(
      "# comment\r\nmtllib x.mtl\r\no thing\r\ng part\r\ns 1\r\nusemtl red\r\nv 0 0 0 # inline\r\n"
      "v 1 0 0\r\nv +0 1.0e0 0\r\n\r\nf 1 2 3\r\n",
      "crlf.obj");
  EXPECT_EQ(m.indices.size(), 3u);
  EXPECT_EQ(m.positions[2], glm::dvec3(0, 1, 0));
}

TEST(SceneLoader, ObjForwardReferenceAllowed) {
  const Mesh m = parse_obj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "fwd.obj");
  EXPECT_EQ(m.indices.size(), 3u);
}

TEST(SceneLoader, ObjErrors) {
  SceneError e = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 7);
  EXPECT_TRUE(has(e, "OBJ indices start at 1"));
  EXPECT_EQ(e.file(), "test.obj");

  e = obj_error("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\nf  1 2 7\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.column(), 8);
  EXPECT_TRUE(has(e, "vertex index 7 is out of range; the file has 3 vertices")) << e.what();

  e = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 7);
  EXPECT_TRUE(has(e, "reaches before the first vertex; only 3 defined so far")) << e.what();

  e = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.column(), 16);
  EXPECT_TRUE(has(e, "normal index 2 is out of range")) << e.what();

  e = obj_error("v 0 0\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 1);
  EXPECT_TRUE(has(e, "needs 3 coordinates, got 2"));

  e = obj_error("v 0 0 0\nv 1 0 0\nf 1 2\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(has(e, "at least 3 corners"));

  e = obj_error("v 0 0 0\n  l 1 2\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 3);
  EXPECT_TRUE(has(e, "not supported"));

  e = obj_error("v 0 0 0\nKd 1 1 1\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_TRUE(has(e, "unknown OBJ statement 'Kd'"));

  e = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n");
  EXPECT_TRUE(has(e, "v, v/vt, v//vn or v/vt/vn"));

  e = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/5 2 3\n");
  EXPECT_EQ(e.column(), 5);
  EXPECT_TRUE(has(e, "texture coordinate index 5 is out of range"));

  e = obj_error("v 1e999 0 0\n");
  EXPECT_EQ(e.column(), 3);
  EXPECT_TRUE(has(e, "does not fit a double"));
}

TEST(SceneLoader, ObjMissingNormalsAreSmooth) {
  // A tetrahedron corner shared by three faces gets the normalized sum of their area vectors.
  const Mesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", "t.obj");
  ASSERT_EQ(m.positions.size(), 4u);
  const glm::dvec3 n0 = m.normals[0];
  EXPECT_NEAR(n0.x, -1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(n0.y, -1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(n0.z, -1.0 / std::sqrt(3.0), 1e-12);
}

// Meshes in /work/shared/data; the repository must work without them.
void check_shared_obj(const char* file, size_t vertices, size_t faces) {
  const std::string path = std::string(RG1_SHARED_DATA_DIR) + "/" + file;
  if (!fs::exists(path)) GTEST_SKIP() << path << " not present";
  const Mesh m = read_obj(path);
  EXPECT_EQ(m.name, path);
  EXPECT_EQ(m.positions.size(), vertices);  // no vn: one vertex per position
  EXPECT_EQ(m.indices.size(), 3 * faces);   // the files hold triangles only
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& p : m.positions) centre += p / static_cast<double>(m.positions.size());
  size_t unit = 0, outward = 0;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    unit += std::abs(glm::length(m.normals[i]) - 1.0) < 1e-9;
    outward += glm::dot(m.normals[i], m.positions[i] - centre) > 0.0;
  }
  EXPECT_GE(unit, m.positions.size() * 99 / 100);
  // Computed normals follow the winding: mostly outward means counter-clockwise from outside.
  EXPECT_GT(outward, m.positions.size() * 3 / 4);
}

TEST(SceneLoader, ObjBunny) { check_shared_obj("bunny.obj", 1839, 3674); }
TEST(SceneLoader, ObjTeapot) { check_shared_obj("teapot.obj", 529, 992); }
