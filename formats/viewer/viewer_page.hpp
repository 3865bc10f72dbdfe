// The text of `spax view`'s page (formats/viewer/viewer_page.cpp): index.html and viewer.js.
#pragma once

namespace spax {

const char* viewer_html();
const char* viewer_script();

}  // namespace spax
