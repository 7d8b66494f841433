// gear-rattle API client: the request and response types are generated into schema.d.ts from
// openapi/openapi.json (clients/generate.sh); openapi-fetch turns them into typed calls, e.g.
//   const api = createGearRattleClient("http://127.0.0.1:8000");
//   const { data, error } = await api.POST("/v1/plc", { body: { model: {...} } });
import createClient from "openapi-fetch";
import type { components, paths } from "./schema";

export type { components, paths };
export type Schemas = components["schemas"];

export function createGearRattleClient(baseUrl: string, init: { headers?: Record<string, string> } = {}) {
  return createClient<paths>({ baseUrl, headers: init.headers });
}
