#include <chrono>

#include <doctest/doctest.h>

#include "app/file_watch.h"
#include "tests/app/app_test_support.h"

using namespace facet;

TEST_CASE("FileWatcher reports changed, created and removed files once") {
    const auto dir = test::temp_dir("app-watch");
    const auto a = dir / "a.json", b = dir / "b.glsl";
    test::write_text(a, "1");
    app::FileWatcher w;
    w.watch({a, b, a});  // b does not exist yet; duplicates collapse
    CHECK(w.files().size() == 2);
    CHECK(w.poll().empty());

    test::write_text(a, "22");  // size changes
    CHECK(w.poll() == std::vector<std::filesystem::path>{a});
    CHECK(w.poll().empty());

    test::write_text(a, "33");  // same size: the mtime tells
    std::filesystem::last_write_time(a,
                                     std::filesystem::last_write_time(a) + std::chrono::seconds(2));
    CHECK(w.poll() == std::vector<std::filesystem::path>{a});

    test::write_text(b, "void main(){}");
    CHECK(w.poll() == std::vector<std::filesystem::path>{b});
    std::filesystem::remove(b);
    CHECK(w.poll() == std::vector<std::filesystem::path>{b});
    CHECK(w.poll().empty());
}
