/**
 * The Lua scripts of the Redis room directory. Redis runs a script as one step, so a quick-join's
 * pick of the fullest room and the place it holds there cannot interleave with another node's: no
 * two nodes send more players to a room than it has places. Keys (all under `nvmc:`):
 *
 * - `nodes` (set): the node numbers that registered;
 * - `node:{n}` (string, TTL): node n's public address, refreshed while it lives;
 * - `rooms:{n}` (string, TTL): node n's rooms as JSON (`RoomSummary[]`);
 * - `players:{n}` (hash, TTL + grace): token → JSON `[playerId, name, roomId]` of node n's players;
 * - `held` (hash): reservation id → `roomId:expiresAtMs` (quick-join places held, not yet taken);
 * - `placeholders` (hash): room id → `node:places:expiresAtMs` (quick rooms told to open, not yet listed);
 * - `transfer:{token}` (string, TTL): a player on the way to another node (JSON `Transfer`).
 */

/**
 * Quick-join. ARGV: now (ms), asking node, candidate room id, places of a quick room, reservation
 * lifetime (ms). Returns `{roomId, node, created (0/1), reservation}`.
 */
export const quickJoinScript = `
local now = tonumber(ARGV[1])
local asking = ARGV[2]
local lifetime = tonumber(ARGV[5])
local held = {}
local entries = redis.call('HGETALL', 'nvmc:held')
for i = 1, #entries, 2 do
  local room, expires = string.match(entries[i + 1], '^(%d+):(%d+)$')
  if tonumber(expires) <= now then
    redis.call('HDEL', 'nvmc:held', entries[i])
  else
    held[room] = (held[room] or 0) + 1
  end
end
local listed = {}
local bestRoom, bestNode, bestTaken = nil, nil, -1
for _, node in ipairs(redis.call('SMEMBERS', 'nvmc:nodes')) do
  if redis.call('EXISTS', 'nvmc:node:' .. node) == 1 then
    local text = redis.call('GET', 'nvmc:rooms:' .. node)
    if text then
      for _, room in ipairs(cjson.decode(text)) do
        local id = string.format('%d', room.id)
        listed[id] = true
        local taken = room.players + (held[id] or 0)
        if room.phase ~= 'finished' and taken < room.maxPlayers and taken > bestTaken then
          bestRoom, bestNode, bestTaken = id, node, taken
        end
      end
    end
  end
end
local placeholders = redis.call('HGETALL', 'nvmc:placeholders')
for i = 1, #placeholders, 2 do
  local id = placeholders[i]
  local node, places, expires = string.match(placeholders[i + 1], '^(%d+):(%d+):(%d+)$')
  if listed[id] or tonumber(expires) <= now or redis.call('EXISTS', 'nvmc:node:' .. node) == 0 then
    redis.call('HDEL', 'nvmc:placeholders', id)
  else
    local taken = held[id] or 0
    if taken < tonumber(places) and taken > bestTaken then
      bestRoom, bestNode, bestTaken = id, node, taken
    end
  end
end
local reservation = 'r' .. redis.call('INCR', 'nvmc:reservation-ids')
local created = 0
if not bestRoom then
  bestRoom, bestNode, created = ARGV[3], asking, 1
  redis.call('HSET', 'nvmc:placeholders', bestRoom, asking .. ':' .. ARGV[4] .. ':' .. (now + lifetime))
end
redis.call('HSET', 'nvmc:held', reservation, bestRoom .. ':' .. (now + lifetime))
return {bestRoom, bestNode, created, reservation}
`;

/**
 * A token this node never gave. ARGV: token hex, asking node. Returns `{'transfer', json}`,
 * `{'elsewhere', url, json}`, `{'roomGone', json}` or `{'unknown'}`.
 */
export const claimTokenScript = `
local token = ARGV[1]
local moving = redis.call('GET', 'nvmc:transfer:' .. token)
if moving then
  redis.call('DEL', 'nvmc:transfer:' .. token)
  return {'transfer', moving}
end
for _, node in ipairs(redis.call('SMEMBERS', 'nvmc:nodes')) do
  if node ~= ARGV[2] then
    local player = redis.call('HGET', 'nvmc:players:' .. node, token)
    if player then
      local url = redis.call('GET', 'nvmc:node:' .. node)
      if url then return {'elsewhere', url, player} end
      redis.call('HDEL', 'nvmc:players:' .. node, token)
      return {'roomGone', player}
    end
  end
end
return {'unknown'}
`;
