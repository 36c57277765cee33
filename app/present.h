#pragma once
// Showing the pipeline's output in the window: a blit of the output texture to the default
// framebuffer, and reading the window's back buffer for --screenshot. (The only GL the host
// issues itself; the frame is the executor's.)
#include "core/gl/objects.h"
#include "core/image/image.h"
#include "graph/pass.h"

namespace facet::app {

class Presenter {
public:
    Presenter();
    // Copies a single-sample colour texture to the default framebuffer, (0,0)-(w,h), stretched
    // with linear filtering if the sizes differ. Values are copied as stored (no sRGB step).
    void blit_to_window(const graph::TextureView& view, int window_w, int window_h);
    // The default framebuffer's back buffer as 8-bit RGB, top row first.
    Image read_window(int window_w, int window_h) const;

private:
    gl::Framebuffer fbo_;
    GLuint attached_ = 0;
};

}  // namespace facet::app
