#include "core/io/text_buffer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <utility>

namespace acrl {
namespace {

TEST(TextBuffer, AppendsTextInOrder) {
  TextBuffer b;
  EXPECT_EQ(b.view(), "");
  b.append("step,time_s\r\n");
  b.append("");
  b.append("0,0\r\n");
  EXPECT_EQ(b.view(), "step,time_s\r\n0,0\r\n");
  EXPECT_EQ(b.size(), 18u);
}

TEST(TextBuffer, RoomIsFilledInPlaceAndOnlyWhatIsKeptCounts) {
  TextBuffer b;
  b.append("a,");
  char* p = b.room(32);
  std::memcpy(p, "12345678", 8);  // a writer may store past what it keeps
  b.setEnd(p + 3);
  EXPECT_EQ(b.view(), "a,123");
  p = b.room(32);
  *p++ = 'x';
  b.setEnd(p);
  EXPECT_EQ(b.view(), "a,123x");
}

TEST(TextBuffer, GrowingKeepsTheTextAndClearKeepsTheMemory) {
  TextBuffer b;
  std::string expected;
  for (int i = 0; i < 100000; ++i) {  // many growths, from nothing to about 590 kB
    const std::string field = std::to_string(i) + ",";
    b.append(field);
    expected += field;
  }
  EXPECT_EQ(b.view(), expected);
  const std::size_t capacity = b.capacity();
  EXPECT_GE(capacity, expected.size());
  const char* const memory = b.view().data();
  b.clear();
  EXPECT_EQ(b.view(), "");
  EXPECT_EQ(b.capacity(), capacity);
  b.append("again");
  EXPECT_EQ(b.view(), "again");
  EXPECT_EQ(b.view().data(), memory);  // the same pages, not new ones
}

TEST(TextBuffer, ReserveMakesRoomThatFillingDoesNotMove) {
  TextBuffer b;
  b.append("header\r\n");
  b.reserve(1 << 20);
  EXPECT_GE(b.capacity(), std::size_t{1} << 20);
  const char* const memory = b.view().data();
  for (int i = 0; i < 1000; ++i) b.append(std::string(1000, 'x'));
  EXPECT_EQ(b.view().data(), memory);
  EXPECT_EQ(b.size(), 8u + 1000u * 1000u);
  EXPECT_EQ(b.view().substr(0, 9), "header\r\nx");
}

TEST(TextBuffer, MovingHandsTheTextOver) {
  TextBuffer a;
  a.append("runs");
  TextBuffer b = std::move(a);
  EXPECT_EQ(b.view(), "runs");
  a.append("again");  // the moved-from buffer is empty and usable
  EXPECT_EQ(a.view(), "again");
  TextBuffer c;
  c.append("old");
  c = std::move(b);
  EXPECT_EQ(c.view(), "runs");
}

}  // namespace
}  // namespace acrl
