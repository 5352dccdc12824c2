-- bench/wrk_post.lua - wrk script for bench_service.sh: POST /v1/jobs with a distinct small
-- 1-D sphere case per request (the speed carries thread number and a counter, so no two
-- requests resolve to the same case), counting the 201 answers.
-- wrk ... -s bench/wrk_post.lua URL -- SALT OUTPUTS   (OUTPUTS "default": no outputs member, the
-- default outputs with the 200-sample trajectory)
local threads = {}
local next_id = 0

function setup(thread)
    thread:set("tid", next_id)
    next_id = next_id + 1
    table.insert(threads, thread)
end

function init(args)
    salt = tonumber(args[1] or "0")
    outputs = args[2] or '["penetration"]'
    counter = 0
    created = 0
    other = 0
end

function request()
    counter = counter + 1
    local tail = outputs == "default" and "}" or string.format(', "outputs": %s}', outputs)
    local body = string.format('{"projectile": {"shape": "sphere", "diameter": "0.25 in", "material": "steel"}, '
        .. '"impact": {"velocity": "%d.%07d ft/s"}, "target": {"layers": [{"material": "gelatin-20"}]}%s',
        600 + salt * 16 + tid, counter, tail)
    return wrk.format("POST", "/v1/jobs", {["Content-Type"] = "application/json"}, body)
end

function response(status, headers, body)
    if status == 201 then created = created + 1 else other = other + 1 end
end

function done(summary, latency, requests)
    local c, o = 0, 0
    for _, t in ipairs(threads) do
        c = c + t:get("created")
        o = o + t:get("other")
    end
    io.write(string.format("RESULT requests=%d created=%d other=%d errors=%d seconds=%.3f p50_ms=%.3f p99_ms=%.3f max_ms=%.3f\n",
        summary.requests, c, o, summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.status
        + summary.errors.timeout, summary.duration / 1e6, latency:percentile(50) / 1e3, latency:percentile(99) / 1e3,
        latency.max / 1e3))
end
