// The MAVLink peer of tests/tst_mavlink_peer.cpp: an independent codec (node-mavlink, with the
// message classes of mavlink-mappings' minimal and common dialects) behind a line protocol.
//
// One JSON object a line on stdin, one JSON object a line on stdout, in the same order:
//   {"op":"encode","message":"PARAM_VALUE","fields":{...},"sysid":1,"compid":1,"seq":7,"version":2}
//       -> {"hex":"fd..."}            the frame, by MavLinkProtocolV1/V2.serialize()
//   {"op":"decode","hex":"fd..."}
//       -> {"message":"PARAM_VALUE","fields":{...},"sysid":..,"compid":..,"seq":..,"version":2,
//           "payloadLength":..,"incompatFlags":..,"compatFlags":..}
//          read by MavLinkPacketSplitter (framing, CRC) piped into MavLinkPacketParser, then
//          protocol.data(payload, class)
//   anything that goes wrong -> {"error":"..."}
//
// Fields are named as in common.xml (param_id, time_usec, ...). So that every value survives JSON
// exactly: float fields travel as their 32-bit pattern (an unsigned integer; arrays of them for
// float[]), double fields as their 64-bit pattern in a decimal string, 64-bit integers as decimal
// strings, char arrays as strings of code points 0..255 (one a byte). Everything else is a number.
import readline from 'node:readline';
import { finished } from 'node:stream/promises';
import { MavLinkPacketParser, MavLinkPacketSplitter, MavLinkProtocolV1, MavLinkProtocolV2 } from 'node-mavlink';
import { common, minimal } from 'mavlink-mappings';

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const BY_NAME = new Map(Object.values(REGISTRY).map(c => [c.MSG_NAME, c]));

const scratch = new DataView(new ArrayBuffer(8));
const floatOfBits = bits => { scratch.setUint32(0, Number(bits) >>> 0, true); return scratch.getFloat32(0, true); };
const bitsOfFloat = value => { scratch.setFloat32(0, value, true); return scratch.getUint32(0, true); };
const doubleOfBits = bits => { scratch.setBigUint64(0, BigInt(bits), true); return scratch.getFloat64(0, true); };
const bitsOfDouble = value => { scratch.setFloat64(0, value, true); return scratch.getBigUint64(0, true).toString(); };

function toNode(type, value) {
    switch (type) {
    case 'float': return floatOfBits(value);
    case 'float[]': return value.map(floatOfBits);
    case 'double': return doubleOfBits(value);
    case 'double[]': return value.map(doubleOfBits);
    case 'int64_t': case 'uint64_t': return BigInt(value);
    case 'int64_t[]': case 'uint64_t[]': return value.map(v => BigInt(v));
    default: return value; // numbers, number arrays, char[] strings
    }
}

function fromNode(type, value) {
    switch (type) {
    case 'float': return bitsOfFloat(value);
    case 'float[]': return value.map(bitsOfFloat);
    case 'double': return bitsOfDouble(value);
    case 'double[]': return value.map(bitsOfDouble);
    case 'int64_t': case 'uint64_t': return value.toString();
    case 'int64_t[]': case 'uint64_t[]': return value.map(v => v.toString());
    default: return value;
    }
}

function encode(request) {
    const clazz = BY_NAME.get(request.message);
    if (!clazz) throw new Error(`unknown message ${request.message}`);
    const message = new clazz();
    const fields = request.fields || {};
    for (const [source, value] of Object.entries(fields)) {
        const field = clazz.FIELDS.find(f => f.source === source);
        if (!field) throw new Error(`${request.message} has no field ${source}`);
        message[field.name] = toNode(field.type, value);
    }
    const sysid = request.sysid ?? 1, compid = request.compid ?? 1, seq = request.seq ?? 0;
    let protocol;
    if (request.version === 1) protocol = new MavLinkProtocolV1(sysid, compid);
    else if (request.version === 2 || request.version === undefined) protocol = new MavLinkProtocolV2(sysid, compid);
    else throw new Error(`unknown version ${request.version}`);
    return { hex: protocol.serialize(message, seq).toString('hex') };
}

async function decode(request) {
    const splitter = new MavLinkPacketSplitter();
    const parser = new MavLinkPacketParser();
    const packets = [];
    parser.on('data', packet => packets.push(packet));
    splitter.pipe(parser);
    splitter.end(Buffer.from(request.hex, 'hex'));
    await finished(parser);
    if (packets.length !== 1) {
        throw new Error(`${packets.length} packets read (valid ${splitter.validPackages}, `
            + `bad CRC ${splitter.invalidPackages}, unknown id ${splitter.unknownPackagesCount})`);
    }
    const packet = packets[0];
    const clazz = REGISTRY[packet.header.msgid];
    if (!clazz) throw new Error(`no class for message id ${packet.header.msgid}`);
    const data = packet.protocol.data(packet.payload, clazz);
    const fields = {};
    for (const field of clazz.FIELDS) fields[field.source] = fromNode(field.type, data[field.name]);
    return {
        message: clazz.MSG_NAME,
        fields,
        sysid: packet.header.sysid,
        compid: packet.header.compid,
        seq: packet.header.seq,
        version: packet.protocol instanceof MavLinkProtocolV2 ? 2 : 1,
        payloadLength: packet.header.payloadLength,
        incompatFlags: packet.header.incompatibilityFlags,
        compatFlags: packet.header.compatibilityFlags,
    };
}

const lines = readline.createInterface({ input: process.stdin, crlfDelay: Infinity });
for await (const line of lines) {
    if (!line.trim()) continue;
    let answer;
    try {
        const request = JSON.parse(line);
        if (request.op === 'encode') answer = encode(request);
        else if (request.op === 'decode') answer = await decode(request);
        else throw new Error(`unknown op ${request.op}`);
    } catch (e) {
        answer = { error: String(e && e.message ? e.message : e) };
    }
    process.stdout.write(JSON.stringify(answer) + '\n');
}
