// escape_markup: the one markup escape of the replay page, the study's SVG/HTML
// (Html) and the trajectory SVG (StrictXml).
#include "shoal/observer/markup_escape.hpp"

#include <string>

#include <gtest/gtest.h>

namespace shoal::observer {
namespace {

TEST(EscapeMarkup, GivenMarkupCharacters_WhenEscapedForHtml_ThenAmpLtGtQuoteAreEntitiesAndTheRestStays) {
  EXPECT_EQ(escape_markup("a<b>&\"c\" 'd'\x01\n\t"), "a&lt;b&gt;&amp;&quot;c&quot; 'd'\x01\n\t");
}

TEST(EscapeMarkup, GivenMarkupAndControlCharacters_WhenEscapedAsStrictXml_ThenApostropheIsAnEntityAndControlsAreSpaces) {
  EXPECT_EQ(escape_markup("a<b>&\"c\" 'd'\x01\x1f\n\t", MarkupEscape::StrictXml),
            "a&lt;b&gt;&amp;&quot;c&quot; &apos;d&apos;  \n\t");
}

TEST(EscapeMarkup, GivenUtf8Text_WhenEscapedEitherWay_ThenItsBytesAreKept) {
  const std::string text = "\xce\xb1_A = 0.5 \xe2\x80\x93 \xc2\xb1";  // α_A = 0.5 – ±
  EXPECT_EQ(escape_markup(text), text);
  EXPECT_EQ(escape_markup(text, MarkupEscape::StrictXml), text);
}

}  // namespace
}  // namespace shoal::observer
