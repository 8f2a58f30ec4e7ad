// The page's files are served from one folder and nothing outside it, however the path is spelt.
#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>

#include "errand/studio/static_files.hpp"
#include "studio_fixture.hpp"

namespace errand::studio {
namespace {

void write(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

class StaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    base = testing::fresh_folder("static");
    root = base / "web";
    write(root / "index.html", "<html>studio</html>");
    write(root / "assets" / "studio.js", "console.log('studio')");
    write(base / "secret.txt", "do not serve");
    std::filesystem::create_symlink(base / "secret.txt", root / "leak.txt");
    std::filesystem::create_directory_symlink(base, root / "up");
    std::filesystem::create_symlink(root / "index.html", root / "home.html");
  }
  std::filesystem::path base;
  std::filesystem::path root;
};

TEST_F(StaticFiles, ResolvesFilesAndFolderIndexes) {
  EXPECT_EQ(resolve_static_file(root, "/"), std::filesystem::canonical(root / "index.html"));
  EXPECT_EQ(resolve_static_file(root, "/index.html"), std::filesystem::canonical(root / "index.html"));
  EXPECT_EQ(resolve_static_file(root, "/assets//studio.js"), std::filesystem::canonical(root / "assets/studio.js"));
  // A symlink that stays inside the folder is fine.
  EXPECT_EQ(resolve_static_file(root, "/home.html"), std::filesystem::canonical(root / "index.html"));
  EXPECT_EQ(resolve_static_file(root, "/missing.js"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "/assets"), std::nullopt);  // a folder without index.html
}

TEST_F(StaticFiles, NeverLeavesTheFolder) {
  EXPECT_EQ(resolve_static_file(root, "/../secret.txt"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "/assets/../../secret.txt"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "/assets/./studio.js"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "/leak.txt"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "/up/secret.txt"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "/..\\secret.txt"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, (base / "secret.txt").string()), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, "relative.txt"), std::nullopt);
  EXPECT_EQ(resolve_static_file(root, std::string_view("/index.html\0.js", 15)), std::nullopt);
}

TEST_F(StaticFiles, ContentTypesByExtension) {
  EXPECT_EQ(content_type_for("a/index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(content_type_for("studio.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(content_type_for("studio.css"), "text/css; charset=utf-8");
  EXPECT_EQ(content_type_for("blob.bin"), "application/octet-stream");
}

TEST_F(StaticFiles, ServerRefusesTraversalInEverySpelling) {
  StudioOptions options;
  options.world_dir = testing::write_small_world("static");
  options.port = 0;
  options.static_dir = root;
  testing::RunningStudio studio(options);
  auto client = studio.client();
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->body, "<html>studio</html>");
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(client.Get("/assets/studio.js")->status, 200);

  for (const char* path : {"/../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E/secret.txt", "/assets/%2e%2e/%2e%2e/secret.txt",
                           "/..%2fsecret.txt", "/%2e%2e%2fsecret.txt", "/leak.txt", "/up/secret.txt", "//etc/passwd",
                           "/%2fetc%2fpasswd", "/..%5csecret.txt"}) {
    auto result = client.Get(path);
    ASSERT_TRUE(result) << path;
    EXPECT_EQ(result->status, 404) << path;
    EXPECT_EQ(result->body.find("do not serve"), std::string::npos) << path;
    EXPECT_EQ(result->body.find("root:"), std::string::npos) << path;
  }
}

}  // namespace
}  // namespace errand::studio
