// The RAII layer over HDF5: exact round trips, errors that name the file and the object, and
// damage detected rather than read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "io/h5/atomic_file.hpp"
#include "io/h5/attribute.hpp"
#include "io/h5/checksum.hpp"
#include "io/h5/file.hpp"
#include "io/store_testing.hpp"

namespace benthic::h5 {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(H5, ColumnsGrowByRowsAndReadBackExactly) {
  const test::TempDirectory dir;
  const auto path = dir / "columns.h5";
  const std::vector<double> values{0.1, -0.0, std::numeric_limits<double>::denorm_min(), 1e308};
  const std::vector<std::uint64_t> big{0, std::numeric_limits<std::uint64_t>::max()};
  const std::vector<std::string> texts{"", "a reason", "ünïcode"};
  {
    File file = File::create(path);
    {
      const Dataset d = file.create_column<double>("d");
      d.append(values);
      d.append(values);
    }  // a file closes only when nothing opened from it is still open
    file.create_column<std::uint64_t>("u").append(big);
    file.create_column<std::string>("s").append(texts);
    file.close();
  }
  const File file = File::open(path, Access::read_only);
  const Dataset d = file.open_dataset("d");
  EXPECT_EQ(d.rows(), 8u);
  const std::vector<double> tail = d.read_rows<double>(4, 4);
  ASSERT_EQ(tail.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)  // bit for bit, negative zero and denormals included
    EXPECT_EQ(std::bit_cast<std::uint64_t>(tail[i]), std::bit_cast<std::uint64_t>(values[i]));
  EXPECT_EQ(file.read_array<std::uint64_t>("u"), big);
  EXPECT_EQ(file.read_array<std::string>("s"), texts);
}

TEST(H5, TablesKeepTheirWidthAndTruncateToWholeRows) {
  const test::TempDirectory dir;
  File file = File::create(dir / "table.h5");
  Dataset t = file.create_table<std::int32_t>("t", 3);
  t.append(std::vector<std::int32_t>{1, 2, 3, 4, 5, 6});
  EXPECT_EQ(t.shape(), (std::vector<hsize_t>{2, 3}));
  t.resize_rows(1);
  t.append(std::vector<std::int32_t>{7, 8, 9});
  EXPECT_EQ(t.read<std::int32_t>(), (std::vector<std::int32_t>{1, 2, 3, 7, 8, 9}));
  EXPECT_THAT(test::store_error_of([&] {
                t.append(std::vector<std::int32_t>{1, 2});
              }),
              HasSubstr("rows of 3"));
  // A table of width 0 still counts rows (a descriptor-less population).
  Dataset empty = file.create_table<double>("empty", 0);
  empty.append_rows(std::span<const double>(), 5);
  EXPECT_EQ(empty.shape(), (std::vector<hsize_t>{5, 0}));
}

TEST(H5, AttributesRoundTripAndAreReplacedWhateverTheirType) {
  const test::TempDirectory dir;
  File file = File::create(dir / "attributes.h5");
  write_attribute(file, "n", std::int32_t{3});
  write_attribute(file, "n", std::int32_t{4});  // in place
  EXPECT_EQ(read_attribute<std::int32_t>(file, "n"), 4);
  write_attribute(file, "n", std::string("four"));  // another type
  EXPECT_EQ(read_attribute<std::string>(file, "n"), "four");
  write_attribute(file, "names", std::vector<std::string>{"initial", "copy"});
  EXPECT_EQ(read_attribute_list<std::string>(file, "names"),
            (std::vector<std::string>{"initial", "copy"}));
  EXPECT_EQ(attribute_names(file), (std::vector<std::string>{"n", "names"}));
}

TEST(H5, ReadingAsAnotherTypeOrBeyondTheRowsIsRefusedByName) {
  const test::TempDirectory dir;
  const auto path = dir / "typed.h5";
  File file = File::create(path);
  const Group group = file.create_group("g");
  group.create_column<std::int32_t>("small").append(std::vector<std::int32_t>{1, 2});
  write_attribute(group, "count", std::uint64_t{7});
  EXPECT_THAT(test::store_error_of([&] { group.open_dataset("small").read<std::int64_t>(); }),
              AllOf(HasSubstr(path.string()), HasSubstr("/g/small"), HasSubstr("int32"),
                    HasSubstr("expected int64")));
  EXPECT_THAT(
      test::store_error_of([&] { group.open_dataset("small").read_rows<std::int32_t>(1, 2); }),
      AllOf(HasSubstr("/g/small"), HasSubstr("has 2 rows")));
  EXPECT_THAT(test::store_error_of([&] { read_attribute<std::int32_t>(group, "count"); }),
              AllOf(HasSubstr("/g"), HasSubstr("'count' is uint64")));
  EXPECT_THAT(test::store_error_of([&] { group.open_dataset("missing"); }),
              AllOf(HasSubstr(path.string()), HasSubstr("/g: dataset 'missing' is missing")));
}

TEST(H5, FilesThatAreNotWholeHdf5AreReportedWithWhatIsWrong) {
  const test::TempDirectory dir;
  const auto text = dir / "notes.h5";
  std::ofstream(text) << "not HDF5 at all\n";
  EXPECT_THAT(test::store_error_of([&] { File::open(text, Access::read_only); }),
              AllOf(HasSubstr(text.string()), HasSubstr("not an HDF5 file")));
  EXPECT_THAT(test::store_error_of([&] { File::open(dir / "absent.h5", Access::read_only); }),
              HasSubstr("no such file"));

  const auto cut = dir / "cut.h5";
  {
    File file = File::create(cut);
    file.create_column<double>("d").append(std::vector<double>(5000, 1.5));
    file.close();
  }
  test::truncate_file(cut, std::filesystem::file_size(cut) / 2);
  EXPECT_THAT(
      test::store_error_of([&] { File::open(cut, Access::read_only); }),
      AllOf(HasSubstr(cut.string()), HasSubstr("damaged HDF5 file"), HasSubstr("truncated")));

  const auto foreign = dir / "foreign.h5";
  File::create(foreign).close();
  EXPECT_THAT(test::store_error_of([&] { open_schema(foreign, "benthic-run", 1); }),
              HasSubstr("not one of benthic's"));
}

TEST(H5, ADamagedChunkIsDetectedByItsChecksum) {
  const test::TempDirectory dir;
  const auto path = dir / "chunk.h5";
  haddr_t address = 0;
  {
    File file = File::create(path);
    const Dataset d = file.create_column<double>("d");
    std::vector<double> values(1000);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = 0.001 * static_cast<double>(i);
    d.append(values);
    file.flush();
    hsize_t size = 0;
    unsigned mask = 0;
    const hid_t space = H5Dget_space(d.id());
    ASSERT_GE(H5Dget_chunk_info(d.id(), space, 0, nullptr, &mask, &address, &size), 0);
    H5Sclose(space);
  }
  test::flip_byte(path, address + 10);
  const File file = File::open(path, Access::read_only);
  EXPECT_THAT(test::store_error_of([&] { file.open_dataset("d").read<double>(); }),
              AllOf(HasSubstr("/d"), HasSubstr("cannot read")));
}

TEST(H5, ContentChecksumSeesValuesNotLayout) {
  const test::TempDirectory dir;
  auto make = [&](const std::string& name, int pieces, double last) {
    File file = File::create(dir / name);
    const Dataset d = file.create_column<double>("d");
    for (int p = 0; p < pieces; ++p)
      d.append(std::vector<double>(static_cast<std::size_t>(12 / pieces), 2.0));
    d.write_rows(11, std::span<const double>(&last, 1));
    write_attribute(file, "label", std::string("x"));
    return file;
  };
  const File one = make("one.h5", 1, 3.0), three = make("three.h5", 3, 3.0),
             other = make("other.h5", 1, 3.5);
  EXPECT_EQ(content_checksum(one), content_checksum(three));
  EXPECT_NE(content_checksum(one), content_checksum(other));
  EXPECT_EQ(content_checksum(one, [](const std::string& p) { return p == "/d"; }),
            content_checksum(other, [](const std::string& p) { return p == "/d"; }));
  EXPECT_EQ(content_digests(one).count("/@label"), 1u);
}

TEST(H5, AtomicWritesLeaveTheNewContentAndNoTemporary) {
  const test::TempDirectory dir;
  const auto target = dir / "status.json";
  write_file_atomically(target, "old", Durability::process);
  write_file_atomically(target, "new", Durability::disk);
  std::ifstream in(target);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "new");
  EXPECT_FALSE(std::filesystem::exists(temporary_path(target)));
}

}  // namespace
}  // namespace benthic::h5
