#pragma once
// Runs one built-in pass outside the executor: a hand-made CompiledPass (declared defaults +
// overrides), textures for its slots, a framebuffer with the outputs, and a PassContext. Lets
// the pass tests check a pass's pixels without the compiler or the executor in the loop.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/gl/objects.h"
#include "core/image/image.h"
#include "graph/pass.h"
#include "graph/plan.h"

namespace facet::test {

// A texture the test owns.
struct TestTexture {
    gl::Texture texture;
    graph::TextureView view;
};
TestTexture make_texture(const graph::ResolvedDesc& desc, const std::string& label);
// A single-sample float texture filled with `rgba` (width*height*4 floats, rows bottom-up as GL).
TestTexture make_float_texture(int width, int height, const std::vector<float>& rgba,
                               graph::Format format = graph::Format::RGBA32F);
// A buffer the test owns, mapped as the executor maps buffer resources (persistent, coherent).
struct TestBuffer {
    gl::Buffer buffer;
    graph::BufferView view;
};
TestBuffer make_buffer(std::uint64_t bytes, const std::string& label);
// Reads a single-sample colour texture as float RGBA (rows bottom-up, as GL stores them).
std::vector<float> read_rgba(const graph::TextureView& v);
// Reads a single-sample depth texture.
std::vector<float> read_depth(const graph::TextureView& v);

class PassHarness final : public graph::PassContext {
public:
    // `type_name` from passes::builtin_registry(). Params start at their declared defaults.
    PassHarness(const std::string& type_name, const std::string& instance_name = "");
    ~PassHarness() override;

    void set(const std::string& param, graph::ParamValue value);
    void input(const std::string& slot, const graph::TextureView& view);
    void input_array(const std::string& slot, std::vector<graph::TextureView> views);
    // A buffer input slot (SlotKind::Buffer): the buffers of an array, in instance order.
    void input_buffers(const std::string& slot, std::vector<graph::BufferView> views);
    // The buffer of a buffer output slot, created (zero-filled, the size its slot declares) on
    // first use; run() creates every declared buffer output the test did not ask for.
    const graph::BufferView& buffer_output(const std::string& slot);
    // Creates (and owns) the output texture. Returns its view.
    const graph::TextureView& output(const std::string& slot, const graph::ResolvedDesc& desc);
    // Binds an output to layer `view.layer` of a texture the caller owns, as the executor binds
    // an element of a layered array (`shadow_map[]`): the harness attaches that layer.
    const graph::TextureView& output_layer(const std::string& slot, const graph::TextureView& view);
    // A pass instance repeated over the shadow-casting lights: `instance` is its number in the
    // repeat (CompiledPass::instance), `scene_light` the scene light it stands for
    // (ctx.element()). They differ as soon as a light before it casts no shadow.
    void set_light(int scene_light, int instance) {
        light_ = scene_light;
        pass_.repeat = "shadow_lights";
        pass_.instance = instance;
    }
    // Preserve outputs keep what the test wrote into them, as the executor keeps a resource an
    // earlier pass wrote (default: cleared, as for the first pass that writes it).
    void keep_preserved_outputs() { keep_preserved_ = true; }
    // Clear colour for Clear outputs (what the executor takes from `clear_color`).
    void set_clear_color(glm::vec4 c) { clear_color_ = c; }

    // prepare() (first run or after set()) then execute() once.
    void run(graph::FrameData& frame);
    graph::Pass& pass_object() { return *pass_obj_; }

    // PassContext
    const graph::CompiledPass& pass() const override { return pass_; }
    const graph::TextureView* input(std::string_view slot) const override;
    std::vector<graph::TextureView> input_array(std::string_view slot) const override;
    const graph::TextureView* output(std::string_view slot) const override;
    const graph::BufferView* input_buffer(std::string_view slot) const override;
    std::vector<graph::BufferView> input_buffers(std::string_view slot) const override;
    const graph::BufferView* output_buffer(std::string_view slot) const override;
    const graph::TextureView* scratch(std::string_view name) const override;
    // Sized as the compiler sizes them for the frame's scene (the registry's set counts), on
    // every run() whose scene needs another size.
    const graph::BufferView* scratch_buffer(std::string_view name) const override;
    // As the executor: declared inputs take units from kFirstInputUnit in declaration order,
    // an array one per texture (one for a layered array), a buffer none.
    int input_unit(std::string_view slot) const override;
    GLuint target_level(const graph::TextureView& target, int level) override;
    GLuint read_framebuffer(const graph::TextureView& input) override;
    GLuint framebuffer() const override { return fbo_.id(); }
    graph::Extent viewport() const override { return viewport_; }
    graph::FrameData& frame() override { return *frame_; }
    int element() const override { return light_; }
    // What history_valid() answers for every slot (the executor's is per resource; a test
    // sets it as the frame it stands for would have it). Default false: a first frame.
    void set_history_valid(bool valid) { history_valid_ = valid; }
    bool history_valid(std::string_view) const override { return history_valid_; }
    // Content tags, as the executor keeps them per resource: here per texture (the test wires
    // one harness's output texture into the next one's input), shared by every harness.
    void set_content_tag(std::string_view output_slot, std::string tag) override;
    std::string content_tag(std::string_view slot) const override;
    static std::string tag_of(GLuint texture);

private:
    struct Scratch {
        TestTexture tex;
        GLenum attach_point = GL_NONE;
    };
    void rebuild_plan();
    void allocate_scratch(int width, int height, const Scene* scene);
    void allocate_scratch_buffers(const Scene* scene);

    graph::CompiledPass pass_;
    graph::CompiledGraph graph_;
    const graph::PassType* type_ = nullptr;
    std::unique_ptr<graph::Pass> pass_obj_;
    bool prepared_ = false;
    std::map<std::string, graph::TextureView, std::less<>> inputs_;
    std::map<std::string, std::vector<graph::TextureView>, std::less<>> arrays_;
    std::map<std::string, TestTexture, std::less<>> outputs_;
    std::map<std::string, std::vector<graph::BufferView>, std::less<>> buffer_inputs_;
    std::map<std::string, TestBuffer, std::less<>> buffer_outputs_;
    std::map<std::string, Scratch, std::less<>> scratch_;
    std::map<std::string, TestBuffer, std::less<>> scratch_buffers_;
    std::map<std::string, gl::Texture, std::less<>> cube_views_;  // cube_view inputs
    int color_layers_ = 0;  // a layer_attachments output: its layers (colour attachments)
    gl::Framebuffer fbo_, level_fbo_, read_fbo_;
    graph::FrameData* frame_ = nullptr;
    int light_ = -1;
    graph::Extent viewport_;
    glm::vec4 clear_color_{0.0f};
    bool history_valid_ = false;
    bool keep_preserved_ = false;
};

}  // namespace facet::test
