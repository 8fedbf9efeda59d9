#include "render/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace cellsim::render {
namespace {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

}  // namespace

struct VideoWriter::Impl {
    std::filesystem::path path, tmp;
    int width = 0, height = 0;        // the source frames
    int enc_width = 0, enc_height = 0;  // even
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    SwsContext* sws = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    std::int64_t next_pts = 0;
    bool header_written = false, finished = false;

    void fail(const std::string& what, int code) const {
        throw std::runtime_error(path.string() + ": " + what + (code ? ": " + avError(code) : std::string()));
    }
    void encode(const AVFrame* f) {
        int r = avcodec_send_frame(codec, f);
        if (r < 0) fail("encoding a frame", r);
        while ((r = avcodec_receive_packet(codec, packet)) == 0) {
            // Every frame lasts one tick of 1/fps: without it the muxer gives the last frame no duration and
            // the file plays (n - 1)/fps seconds.
            if (packet->duration <= 0) packet->duration = 1;
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            const int w = av_interleaved_write_frame(format, packet);  // takes the packet's data
            if (w < 0) fail("writing a frame", w);
        }
        if (r != AVERROR(EAGAIN) && r != AVERROR_EOF) fail("encoding a frame", r);
    }
    ~Impl() {
        if (format && format->pb) avio_closep(&format->pb);
        if (format) avformat_free_context(format);
        if (codec) avcodec_free_context(&codec);
        if (sws) sws_freeContext(sws);
        if (frame) av_frame_free(&frame);
        if (packet) av_packet_free(&packet);
        if (!finished && !tmp.empty()) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
        }
    }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, const VideoSettings& s) : impl_(std::make_unique<Impl>()) {
    Impl& v = *impl_;
    av_log_set_level(AV_LOG_ERROR);  // libx264's per-file statistics are not for the class
    v.path = path;
    v.tmp = path.string() + ".tmp-" + std::to_string(getpid());
    v.width = s.width_px;
    v.height = s.height_px;
    v.enc_width = s.width_px & ~1;
    v.enc_height = s.height_px & ~1;
    if (v.enc_width < 16 || v.enc_height < 16 || s.frames_per_second < 1 || s.frames_per_second > 240)
        throw std::invalid_argument(path.string() + ": video size or frame rate out of range");

    int r = avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.tmp.c_str());
    if (r < 0 || !v.format) v.fail("cannot set up an MP4 file", r);
    // H.264 through libx264 (Debian's libavcodec59 links it); another H.264 encoder if that is missing.
    const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
    if (!encoder) encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!encoder) v.fail("this libavcodec has no H.264 encoder (Debian's libavcodec59 has libx264)", 0);
    codec_name_ = encoder->name;
    v.stream = avformat_new_stream(v.format, nullptr);
    v.codec = avcodec_alloc_context3(encoder);
    if (!v.stream || !v.codec) v.fail("out of memory", 0);
    v.codec->width = v.enc_width;
    v.codec->height = v.enc_height;
    v.codec->time_base = AVRational{1, s.frames_per_second};
    v.codec->framerate = AVRational{s.frames_per_second, 1};
    v.codec->pix_fmt = AV_PIX_FMT_YUV420P;  // what browsers and slide programs decode
    v.codec->gop_size = 2 * s.frames_per_second;  // a key frame every 2 s: seeking in a slide stays quick
    v.codec->thread_count = 1;  // the encoder runs on a thread of its own beside the simulation
    if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (codec_name_ == "libx264") {
        av_opt_set(v.codec->priv_data, "preset", "veryfast", 0);
        av_opt_set(v.codec->priv_data, "crf", std::to_string(s.quality_crf).c_str(), 0);
    }
    if ((r = avcodec_open2(v.codec, encoder, nullptr)) < 0) v.fail("cannot open the encoder " + codec_name_, r);
    if ((r = avcodec_parameters_from_context(v.stream->codecpar, v.codec)) < 0) v.fail("codec parameters", r);
    v.stream->time_base = v.codec->time_base;
    if ((r = avio_open(&v.format->pb, v.tmp.c_str(), AVIO_FLAG_WRITE)) < 0) v.fail("cannot create " + v.tmp.string(), r);
    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);  // the index first: a browser plays while loading
    r = avformat_write_header(v.format, &options);
    av_dict_free(&options);
    if (r < 0) v.fail("writing the MP4 header", r);
    v.header_written = true;

    v.frame = av_frame_alloc();
    v.packet = av_packet_alloc();
    if (!v.frame || !v.packet) v.fail("out of memory", 0);
    v.frame->format = AV_PIX_FMT_YUV420P;
    v.frame->width = v.enc_width;
    v.frame->height = v.enc_height;
    if ((r = av_frame_get_buffer(v.frame, 0)) < 0) v.fail("frame buffer", r);
    v.sws = sws_getContext(v.enc_width, v.enc_height, AV_PIX_FMT_RGBA, v.enc_width, v.enc_height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!v.sws) v.fail("no RGBA to YUV 4:2:0 conversion", 0);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::addFrame(const std::vector<std::uint8_t>& rgba) {
    Impl& v = *impl_;
    if (v.finished) throw std::logic_error("VideoWriter::addFrame after finish");
    if (rgba.size() != static_cast<std::size_t>(v.width) * v.height * 4)
        throw std::invalid_argument(v.path.string() + ": frame of " + std::to_string(rgba.size()) + " bytes, expected " +
                                    std::to_string(v.width * v.height * 4));
    const int r = av_frame_make_writable(v.frame);
    if (r < 0) v.fail("frame buffer", r);
    const std::uint8_t* src[1] = {rgba.data()};
    const int stride[1] = {4 * v.width};  // the full row: an odd last column is skipped, not sheared
    sws_scale(v.sws, src, stride, 0, v.enc_height, v.frame->data, v.frame->linesize);
    v.frame->pts = v.next_pts++;
    v.encode(v.frame);
    ++frames_;
}

void VideoWriter::finish() {
    Impl& v = *impl_;
    if (v.finished) return;
    v.encode(nullptr);  // drain the encoder's delayed frames
    int r = av_write_trailer(v.format);
    if (r < 0) v.fail("writing the MP4 index", r);
    if ((r = avio_closep(&v.format->pb)) < 0) v.fail("closing the file", r);
    std::error_code ec;
    std::filesystem::rename(v.tmp, v.path, ec);
    if (ec) v.fail("cannot rename " + v.tmp.string() + ": " + ec.message(), 0);
    v.finished = true;
}

VideoWriterQueue::VideoWriterQueue(const std::filesystem::path& path, const VideoSettings& settings, std::size_t max_pending)
    : writer_(std::make_unique<VideoWriter>(path, settings)), codec_name_(writer_->codecName()),
      max_pending_(max_pending), worker_([this] { run(); }) {}

VideoWriterQueue::~VideoWriterQueue() {
    try {
        finish();
    } catch (...) {  // a destructor cannot report: call finish() to see errors
    }
}

void VideoWriterQueue::add(std::vector<std::uint8_t> rgba) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return frames_.size() < max_pending_ || error_ || stopping_; });
    if (error_ || stopping_) return;  // reported by finish()
    frames_.push_back(std::move(rgba));
    changed_.notify_all();
}

void VideoWriterQueue::finish() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (finished_) return;
        stopping_ = true;
    }
    changed_.notify_all();
    if (worker_.joinable()) worker_.join();
    finished_ = true;
    if (!error_) {
        try {
            writer_->finish();
        } catch (...) {
            error_ = std::current_exception();
        }
    }
    if (error_) std::rethrow_exception(error_);
}

std::size_t VideoWriterQueue::pending() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_.size() + (busy_ ? 1 : 0);
}

int VideoWriterQueue::written() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return written_;
}

void VideoWriterQueue::run() {
    while (true) {
        std::vector<std::uint8_t> rgba;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return !frames_.empty() || stopping_; });
            if (frames_.empty()) return;
            rgba = std::move(frames_.front());
            frames_.pop_front();
            busy_ = true;
        }
        changed_.notify_all();
        std::exception_ptr error;
        try {
            writer_->addFrame(rgba);
        } catch (...) {
            error = std::current_exception();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            busy_ = false;
            if (error && !error_) error_ = error;
            if (!error) ++written_;
            if (error_) frames_.clear();
        }
        changed_.notify_all();
    }
}

VideoInfo probeVideo(const std::filesystem::path& path) {
    VideoInfo info;
    AVFormatContext* format = nullptr;
    const auto fail = [&](const std::string& what, int code) {
        throw std::runtime_error(path.string() + ": " + what + (code ? ": " + avError(code) : std::string()));
    };
    int r = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
    if (r < 0) fail("cannot open", r);
    struct Closer {
        AVFormatContext** f;
        AVCodecContext* c = nullptr;
        AVFrame* frame = nullptr;
        AVPacket* packet = nullptr;
        ~Closer() {
            if (packet) av_packet_free(&packet);
            if (frame) av_frame_free(&frame);
            if (c) avcodec_free_context(&c);
            avformat_close_input(f);
        }
    } closer{&format};
    if ((r = avformat_find_stream_info(format, nullptr)) < 0) fail("no stream information", r);
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) fail("no video stream", index);
    const AVStream* stream = format->streams[index];
    const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
    if (!decoder) fail("no decoder", 0);
    closer.c = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(closer.c, stream->codecpar);
    if ((r = avcodec_open2(closer.c, decoder, nullptr)) < 0) fail("cannot open the decoder", r);
    info.codec = decoder->name;
    info.container = format->iformat->name;
    info.width_px = stream->codecpar->width;
    info.height_px = stream->codecpar->height;
    info.frames_per_second = av_q2d(stream->avg_frame_rate);
    info.duration_s = stream->duration > 0 ? stream->duration * av_q2d(stream->time_base)
                                           : format->duration / static_cast<double>(AV_TIME_BASE);
    closer.frame = av_frame_alloc();
    closer.packet = av_packet_alloc();
    const auto drain = [&]() {
        while (avcodec_receive_frame(closer.c, closer.frame) == 0) {
            ++info.frames;
            av_frame_unref(closer.frame);
        }
    };
    while (av_read_frame(format, closer.packet) >= 0) {
        if (closer.packet->stream_index == index && avcodec_send_packet(closer.c, closer.packet) >= 0) drain();
        av_packet_unref(closer.packet);
    }
    avcodec_send_packet(closer.c, nullptr);
    drain();
    return info;
}

}  // namespace cellsim::render
