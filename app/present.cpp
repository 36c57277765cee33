#include "app/present.h"

namespace facet::app {

Presenter::Presenter() : fbo_("facet/present") {}

void Presenter::blit_to_window(const graph::TextureView& view, int w, int h) {
    if (view.texture != attached_) {
        glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, view.texture, 0);
        glNamedFramebufferReadBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
        attached_ = view.texture;
    }
    // Blits obey the scissor test and sRGB encoding; the passes may have left either on.
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    const GLfloat black[4] = {0, 0, 0, 1};
    glClearNamedFramebufferfv(0, GL_COLOR, 0, black);
    const bool same = view.desc.width == w && view.desc.height == h;
    glBlitNamedFramebuffer(fbo_.id(), 0, 0, 0, view.desc.width, view.desc.height, 0, 0, w, h,
                           GL_COLOR_BUFFER_BIT, same ? GL_NEAREST : GL_LINEAR);
}

Image Presenter::read_window(int w, int h) const {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 3;
    img.u8.resize(std::size_t(w) * std::size_t(h) * 3);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, img.u8.data());
    flip_vertical(img);
    return img;
}

}  // namespace facet::app
