#pragma once

#include "MavlinkPeerSupport.h"

#include "device/Mavlink.h"

#include <QJsonObject>
#include <QLatin1String>

#include <cstdint>

/// tst_mavlink_peer's view of each message struct of core/device/Mavlink.h.
namespace mavlinkpeer {

using namespace magbench::mavlink;

/// Per message: random(), json() (the fields by their common.xml names, as the peer speaks them),
/// v1() (what a v1 frame carries: the extensions zeroed), js() (the floats as node-mavlink holds
/// them) and parse().
template <class M> struct Traits;

template <> struct Traits<Heartbeat>
{
    static Heartbeat random(Gen& g, std::uint32_t)
    {
        Heartbeat m;
        m.type = g.integer<std::uint8_t>();
        m.autopilot = g.integer<std::uint8_t>();
        m.baseMode = g.integer<std::uint8_t>();
        m.customMode = g.integer<std::uint32_t>();
        m.systemStatus = g.integer<std::uint8_t>();
        m.mavlinkVersion = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const Heartbeat& m)
    {
        return {{"type", num(m.type)},
                {"autopilot", num(m.autopilot)},
                {"base_mode", num(m.baseMode)},
                {"custom_mode", num(m.customMode)},
                {"system_status", num(m.systemStatus)},
                {"mavlink_version", num(m.mavlinkVersion)}};
    }
    static Heartbeat v1(Heartbeat m) { return m; }
    static Heartbeat js(Heartbeat m) { return m; }
    static Heartbeat parse(std::uint32_t, QByteArrayView p) { return Heartbeat::parse(p); }
};

template <> struct Traits<ParamRequestRead>
{
    static ParamRequestRead random(Gen& g, std::uint32_t)
    {
        ParamRequestRead m;
        m.targetSystem = g.integer<std::uint8_t>();
        m.targetComponent = g.integer<std::uint8_t>();
        m.paramId = g.text(16);
        m.paramIndex = g.integer<std::int16_t>();
        return m;
    }
    static QJsonObject json(const ParamRequestRead& m)
    {
        return {{"target_system", num(m.targetSystem)},
                {"target_component", num(m.targetComponent)},
                {"param_id", chars(m.paramId)},
                {"param_index", num(m.paramIndex)}};
    }
    static ParamRequestRead v1(ParamRequestRead m) { return m; }
    static ParamRequestRead js(ParamRequestRead m) { return m; }
    static ParamRequestRead parse(std::uint32_t, QByteArrayView p)
    {
        return ParamRequestRead::parse(p);
    }
};

template <> struct Traits<ParamRequestList>
{
    static ParamRequestList random(Gen& g, std::uint32_t)
    {
        ParamRequestList m;
        m.targetSystem = g.integer<std::uint8_t>();
        m.targetComponent = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const ParamRequestList& m)
    {
        return {{"target_system", num(m.targetSystem)},
                {"target_component", num(m.targetComponent)}};
    }
    static ParamRequestList v1(ParamRequestList m) { return m; }
    static ParamRequestList js(ParamRequestList m) { return m; }
    static ParamRequestList parse(std::uint32_t, QByteArrayView p)
    {
        return ParamRequestList::parse(p);
    }
};

template <> struct Traits<ParamValue>
{
    static ParamValue random(Gen& g, std::uint32_t)
    {
        ParamValue m;
        m.paramId = g.text(16);
        m.paramValue = g.real();
        m.paramType = g.integer<std::uint8_t>();
        m.paramCount = g.integer<std::uint16_t>();
        m.paramIndex = g.integer<std::uint16_t>();
        return m;
    }
    static QJsonObject json(const ParamValue& m)
    {
        return {{"param_id", chars(m.paramId)},
                {"param_value", bits(m.paramValue)},
                {"param_type", num(m.paramType)},
                {"param_count", num(m.paramCount)},
                {"param_index", num(m.paramIndex)}};
    }
    static ParamValue v1(ParamValue m) { return m; }
    static ParamValue js(ParamValue m)
    {
        m.paramValue = throughJs(m.paramValue);
        return m;
    }
    static ParamValue parse(std::uint32_t, QByteArrayView p) { return ParamValue::parse(p); }
};

template <> struct Traits<ParamSet>
{
    static ParamSet random(Gen& g, std::uint32_t)
    {
        ParamSet m;
        m.targetSystem = g.integer<std::uint8_t>();
        m.targetComponent = g.integer<std::uint8_t>();
        m.paramId = g.text(16);
        m.paramValue = g.real();
        m.paramType = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const ParamSet& m)
    {
        return {{"target_system", num(m.targetSystem)},
                {"target_component", num(m.targetComponent)},
                {"param_id", chars(m.paramId)},
                {"param_value", bits(m.paramValue)},
                {"param_type", num(m.paramType)}};
    }
    static ParamSet v1(ParamSet m) { return m; }
    static ParamSet js(ParamSet m)
    {
        m.paramValue = throughJs(m.paramValue);
        return m;
    }
    static ParamSet parse(std::uint32_t, QByteArrayView p) { return ParamSet::parse(p); }
};

template <class A, class F> void putAxes(QJsonObject& o, const char* what, const A& v, F f)
{
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        o.insert(QLatin1String(axes[i]) + QLatin1String(what), f(v[i]));
}
inline QJsonValue i16(std::int16_t v)
{
    return num(v);
}
inline QJsonValue f32(float v)
{
    return bits(v);
}

template <> struct Traits<ScaledImu>
{
    static ScaledImu random(Gen& g, std::uint32_t id)
    {
        ScaledImu m;
        m.messageId = id;
        m.timeBootMs = g.integer<std::uint32_t>();
        for (auto* a : {&m.acc, &m.gyro, &m.mag})
            for (auto& v : *a)
                v = g.integer<std::int16_t>();
        m.temperature = g.integer<std::int16_t>();
        return m;
    }
    static QJsonObject json(const ScaledImu& m)
    {
        QJsonObject o{{"time_boot_ms", num(m.timeBootMs)}, {"temperature", num(m.temperature)}};
        putAxes(o, "acc", m.acc, i16);
        putAxes(o, "gyro", m.gyro, i16);
        putAxes(o, "mag", m.mag, i16);
        return o;
    }
    static ScaledImu v1(ScaledImu m)
    {
        m.temperature = 0;
        return m;
    }
    static ScaledImu js(ScaledImu m) { return m; }
    static ScaledImu parse(std::uint32_t id, QByteArrayView p) { return ScaledImu::parse(id, p); }
};

template <> struct Traits<RawImu>
{
    static RawImu random(Gen& g, std::uint32_t)
    {
        RawImu m;
        m.timeUsec = g.integer<std::uint64_t>();
        for (auto* a : {&m.acc, &m.gyro, &m.mag})
            for (auto& v : *a)
                v = g.integer<std::int16_t>();
        m.imuId = g.integer<std::uint8_t>();
        m.temperature = g.integer<std::int16_t>();
        return m;
    }
    static QJsonObject json(const RawImu& m)
    {
        QJsonObject o{{"time_usec", u64(m.timeUsec)},
                      {"id", num(m.imuId)},
                      {"temperature", num(m.temperature)}};
        putAxes(o, "acc", m.acc, i16);
        putAxes(o, "gyro", m.gyro, i16);
        putAxes(o, "mag", m.mag, i16);
        return o;
    }
    static RawImu v1(RawImu m)
    {
        m.imuId = 0;
        m.temperature = 0;
        return m;
    }
    static RawImu js(RawImu m) { return m; }
    static RawImu parse(std::uint32_t, QByteArrayView p) { return RawImu::parse(p); }
};

template <> struct Traits<HighresImu>
{
    static HighresImu random(Gen& g, std::uint32_t)
    {
        HighresImu m;
        m.timeUsec = g.integer<std::uint64_t>();
        for (auto* a : {&m.acc, &m.gyro, &m.mag})
            for (auto& v : *a)
                v = g.real();
        for (float* f : {&m.absPressure, &m.diffPressure, &m.pressureAlt, &m.temperature})
            *f = g.real();
        m.fieldsUpdated = g.integer<std::uint16_t>();
        m.imuId = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const HighresImu& m)
    {
        QJsonObject o{{"time_usec", u64(m.timeUsec)},
                      {"abs_pressure", bits(m.absPressure)},
                      {"diff_pressure", bits(m.diffPressure)},
                      {"pressure_alt", bits(m.pressureAlt)},
                      {"temperature", bits(m.temperature)},
                      {"fields_updated", num(m.fieldsUpdated)},
                      {"id", num(m.imuId)}};
        putAxes(o, "acc", m.acc, f32);
        putAxes(o, "gyro", m.gyro, f32);
        putAxes(o, "mag", m.mag, f32);
        return o;
    }
    static HighresImu v1(HighresImu m)
    {
        m.imuId = 0;
        return m;
    }
    static HighresImu js(HighresImu m)
    {
        for (auto* a : {&m.acc, &m.gyro, &m.mag})
            for (auto& v : *a)
                v = throughJs(v);
        for (float* f : {&m.absPressure, &m.diffPressure, &m.pressureAlt, &m.temperature})
            *f = throughJs(*f);
        return m;
    }
    static HighresImu parse(std::uint32_t, QByteArrayView p) { return HighresImu::parse(p); }
};

template <> struct Traits<RequestDataStream>
{
    static RequestDataStream random(Gen& g, std::uint32_t)
    {
        RequestDataStream m;
        m.targetSystem = g.integer<std::uint8_t>();
        m.targetComponent = g.integer<std::uint8_t>();
        m.streamId = g.integer<std::uint8_t>();
        m.rateHz = g.integer<std::uint16_t>();
        m.startStop = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const RequestDataStream& m)
    {
        return {{"target_system", num(m.targetSystem)},
                {"target_component", num(m.targetComponent)},
                {"req_stream_id", num(m.streamId)},
                {"req_message_rate", num(m.rateHz)},
                {"start_stop", num(m.startStop)}};
    }
    static RequestDataStream v1(RequestDataStream m) { return m; }
    static RequestDataStream js(RequestDataStream m) { return m; }
    static RequestDataStream parse(std::uint32_t, QByteArrayView p)
    {
        return RequestDataStream::parse(p);
    }
};

template <> struct Traits<CommandLong>
{
    static CommandLong random(Gen& g, std::uint32_t)
    {
        CommandLong m;
        m.targetSystem = g.integer<std::uint8_t>();
        m.targetComponent = g.integer<std::uint8_t>();
        m.command = g.integer<std::uint16_t>();
        m.confirmation = g.integer<std::uint8_t>();
        for (float& p : m.params)
            p = g.real();
        return m;
    }
    static QJsonObject json(const CommandLong& m)
    {
        QJsonObject o{{"target_system", num(m.targetSystem)},
                      {"target_component", num(m.targetComponent)},
                      {"command", num(m.command)},
                      {"confirmation", num(m.confirmation)}};
        for (int i = 0; i < 7; ++i)
            o.insert(QStringLiteral("param%1").arg(i + 1), bits(m.params[i]));
        return o;
    }
    static CommandLong v1(CommandLong m) { return m; }
    static CommandLong js(CommandLong m)
    {
        for (float& p : m.params)
            p = throughJs(p);
        return m;
    }
    static CommandLong parse(std::uint32_t, QByteArrayView p) { return CommandLong::parse(p); }
};

template <> struct Traits<CommandAck>
{
    static CommandAck random(Gen& g, std::uint32_t)
    {
        CommandAck m;
        m.command = g.integer<std::uint16_t>();
        m.result = g.integer<std::uint8_t>();
        m.progress = g.integer<std::uint8_t>();
        m.resultParam2 = g.integer<std::int32_t>();
        m.targetSystem = g.integer<std::uint8_t>();
        m.targetComponent = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const CommandAck& m)
    {
        return {{"command", num(m.command)},
                {"result", num(m.result)},
                {"progress", num(m.progress)},
                {"result_param2", num(m.resultParam2)},
                {"target_system", num(m.targetSystem)},
                {"target_component", num(m.targetComponent)}};
    }
    static CommandAck v1(CommandAck m)
    {
        m.progress = 0;
        m.resultParam2 = 0;
        m.targetSystem = 0;
        m.targetComponent = 0;
        return m;
    }
    static CommandAck js(CommandAck m) { return m; }
    static CommandAck parse(std::uint32_t, QByteArrayView p) { return CommandAck::parse(p); }
};

template <> struct Traits<StatusText>
{
    static StatusText random(Gen& g, std::uint32_t)
    {
        StatusText m;
        m.severity = g.integer<std::uint8_t>();
        m.text = g.text(50);
        m.textId = g.integer<std::uint16_t>();
        m.chunkSeq = g.integer<std::uint8_t>();
        return m;
    }
    static QJsonObject json(const StatusText& m)
    {
        return {{"severity", num(m.severity)},
                {"text", chars(m.text)},
                {"id", num(m.textId)},
                {"chunk_seq", num(m.chunkSeq)}};
    }
    static StatusText v1(StatusText m)
    {
        m.textId = 0;
        m.chunkSeq = 0;
        return m;
    }
    static StatusText js(StatusText m) { return m; }
    static StatusText parse(std::uint32_t, QByteArrayView p) { return StatusText::parse(p); }
};

} // namespace mavlinkpeer
