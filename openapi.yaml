openapi: 3.1.0
info:
  title: graspd
  version: 0.1.0
  summary: Grasp planning from point clouds.
  description: |
    A robot controller POSTs a point cloud of one object; graspd reconstructs a closed mesh,
    measures it and answers with a force-closure three-finger grasp.

    Units are metres and radians, in the right-handed frame of the input cloud; poses are in
    the same frame; quaternions are `[w, x, y, z]`.

    Planning runs on a bounded worker pool. When every worker is busy and the queue is full the
    answer is 503 with `Retry-After`, at once; a request that waits and runs longer than the
    server's deadline (`--deadline-ms`) is cancelled and answered 503.

    Every error answer has the body `{"error": {"code": "...", "message": "..."}}`; `code` is
    stable (see `ErrorCode`), `message` is for people.

    With auth on (`--auth on`, or `auto`, the default, when the server listens off loopback)
    every route but `/healthz`, `/readyz`, `/openapi.yaml` and the viewer's page and files
    needs `Authorization: Bearer TOKEN`, a key made by `graspd keys create`. Scopes: `plan` (`/v1/analyze`, `/v1/grasp` with
    `learn=false`), `learn` (`/v1/grasp` storing), `report` (outcomes), `read` (list, get,
    export, metrics), `admin` (delete, import, audit; and everything else). 401 with
    `WWW-Authenticate: Bearer` for a missing, malformed, unknown, revoked or expired token;
    403 for a missing scope or an `X-Robot-Id` that contradicts the key's robot; 429 with
    `Retry-After` over the key's rate.
  license:
    name: MIT OR Apache-2.0
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
paths:
  /v1/grasp:
    post:
      operationId: planGrasp
      summary: Plan a force-closure grasp for the object in a cloud.
      description: |
        Reconstructs the object and looks its shape descriptor up in the shared experience
        table. When a stored object lies within the server's similarity threshold
        (`--similarity`, descriptor distance 0.025 by default), is not passed over for reported
        failures, and its stored triplet, carried into this object's frame (centre of mass,
        principal axes, volume^1/3; each axis-sign choice tried), snapped to the new surface
        and re-scored, keeps force closure, a collision-free hand and at least 80 % of
        min(`threshold`, the stored quality): case `known`, `source: experience`, no
        segmentation and no search. Otherwise the object is searched, on its parts when it is
        complex (cases `unknown_simple` and `unknown_complex` of the paper's Table I), and with
        `learn=true` a force-closure result is stored (`stored: true`).
      parameters:
        - $ref: '#/components/parameters/hand'
        - $ref: '#/components/parameters/mu'
        - $ref: '#/components/parameters/samples'
        - $ref: '#/components/parameters/threshold'
        - $ref: '#/components/parameters/stop'
        - $ref: '#/components/parameters/seed'
        - $ref: '#/components/parameters/learn'
        - $ref: '#/components/parameters/graspInclude'
        - $ref: '#/components/parameters/gripper'
        - $ref: '#/components/parameters/contact'
        - $ref: '#/components/parameters/candidates'
        - $ref: '#/components/parameters/frameId'
        - $ref: '#/components/parameters/viewpoint'
        - $ref: '#/components/parameters/plane'
        - $ref: '#/components/parameters/target'
        - name: X-Robot-Id
          in: header
          description: The robot asking (1 to 128 visible ASCII characters); stored with a new entry.
          schema:
            type: string
            maxLength: 128
      requestBody:
        $ref: '#/components/requestBodies/Cloud'
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The grasp, the object it is on, and the stage timings.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/GraspResponse'
          links:
            getStoredEntry:
              operationId: getExperience
              parameters:
                id: '$response.body#/experience_id'
            reportStoredOutcome:
              operationId: reportOutcome
              parameters:
                id: '$response.body#/experience_id'
        '400':
          $ref: '#/components/responses/BadRequest'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/analyze:
    post:
      operationId: analyzeObject
      summary: Reconstruct and measure the object in a cloud; nothing is stored.
      parameters:
        - $ref: '#/components/parameters/seed'
        - $ref: '#/components/parameters/include'
        - $ref: '#/components/parameters/viewpoint'
        - $ref: '#/components/parameters/plane'
        - $ref: '#/components/parameters/target'
      requestBody:
        $ref: '#/components/requestBodies/Cloud'
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The object's measures and the stage timings.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AnalyzeResponse'
        '400':
          $ref: '#/components/responses/BadRequest'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/experiences:
    get:
      operationId: listExperiences
      summary: A page of the experience table, in id order.
      parameters:
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 1000
            default: 100
        - name: after
          in: query
          description: Only entries with a larger id; the previous page's `next_after`.
          schema:
            type: integer
            minimum: -9223372036854775808
            maximum: 9223372036854775807
        - name: robot_id
          in: query
          description: Only the entries this robot stored.
          schema:
            type: string
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The page.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ExperiencePage'
          links:
            nextPage:
              operationId: listExperiences
              parameters:
                after: '$response.body#/next_after'
            getListed:
              operationId: getExperience
              parameters:
                id: '$response.body#/experiences/0/id'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/experiences/{id}:
    parameters:
      - $ref: '#/components/parameters/experienceId'
    get:
      operationId: getExperience
      summary: One entry.
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The entry.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Experience'
          links:
            reportOnEntry:
              operationId: reportOutcome
              parameters:
                id: '$response.body#/id'
            deleteEntry:
              operationId: deleteExperience
              parameters:
                id: '$response.body#/id'
        '404':
          $ref: '#/components/responses/NotFound'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Unavailable'
    delete:
      operationId: deleteExperience
      summary: Delete one entry; lookups no longer find it.
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '204':
          description: Deleted.
        '404':
          $ref: '#/components/responses/NotFound'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/experiences/{id}/outcome:
    parameters:
      - $ref: '#/components/parameters/experienceId'
    post:
      operationId: reportOutcome
      summary: Report whether the entry's grasp held when a robot executed it.
      description: |
        The outcomes give a Beta(2 + successes, 1 + failures) posterior on the probability that
        the grasp holds; an entry whose posterior mean falls under 1/2 (failures outnumbering
        successes by two or more) is passed over by lookups in favour of the next candidate or
        a fresh search, once its failures came from two reporters (robots bound to keys, or
        unbound keys) or from an admin: one robot alone cannot pass an entry over. With a
        key bound to a robot, the report is that robot's.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [success]
              additionalProperties: false
              properties:
                success:
                  type: boolean
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The entry with its new counts.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Experience'
        '400':
          $ref: '#/components/responses/BadRequest'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '404':
          $ref: '#/components/responses/NotFound'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/experiences/export:
    get:
      operationId: exportExperiences
      summary: The whole table as NDJSON, one entry (as `Experience`, without `reliability`) a line, in id order.
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The entries.
          content:
            application/x-ndjson:
              schema:
                type: string
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/experiences/import:
    post:
      operationId: importExperiences
      summary: Store the entries of an export that are not here yet.
      description: |
        All or nothing: a line that is not a valid entry (`invalid_import`, the message names
        the line) stores nothing. Idempotent: an entry whose content hash is already stored is
        left as it is, so the same export imported twice is stored once. The other site's ids
        are not kept; `robot_id`, `created_at` and the outcome counts are.
      requestBody:
        required: true
        content:
          application/x-ndjson:
            description: One `ImportLine` a line (what `GET /v1/experiences/export` writes).
            schema:
              type: string
          application/json:
            description: One entry (an export of one line).
            schema:
              $ref: '#/components/schemas/ImportLine'
            example:
              descriptor: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
              volume: 1.0
              center_of_mass: [0.0, 0.0, 0.0]
              principal_axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
              contacts:
                - {position: [0.5, 0.0, 0.0], normal: [1.0, 0.0, 0.0]}
                - {position: [-0.5, 0.0, 0.0], normal: [-1.0, 0.0, 0.0]}
                - {position: [0.0, 0.5, 0.0], normal: [0.0, 1.0, 0.0]}
              quality: 0.2
              mu: 1.0
              planned_as: unknown_simple
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: What was imported.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ImportReport'
          links:
            getImported:
              operationId: getExperience
              parameters:
                id: '$response.body#/ids/0'
            reportImported:
              operationId: reportOutcome
              parameters:
                id: '$response.body#/ids/0'
            deleteImported:
              operationId: deleteExperience
              parameters:
                id: '$response.body#/ids/0'
        '400':
          $ref: '#/components/responses/BadRequest'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '500':
          $ref: '#/components/responses/Internal'
        '503':
          $ref: '#/components/responses/Unavailable'
  /v1/audit:
    get:
      operationId: listAuditEvents
      summary: A page of the audit trail, oldest first (admin).
      description: |
        Deletes (`experience.delete`), imports (`experience.import`), entries passed over by
        a report (`experience.passed_over`), key creation (`key.create`) and revocation
        (`key.revoke`): when, which key (null with auth off or from the command line), which
        robot, on what.
      parameters:
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 1000
            default: 100
        - name: after
          in: query
          description: Only events with a larger id; the previous page's `next_after`.
          schema:
            type: integer
            minimum: 0
            maximum: 9223372036854775807
      responses:
        '200':
          description: The page.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AuditPage'
          links:
            nextPage:
              operationId: listAuditEvents
              parameters:
                after: '$response.body#/next_after'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '500':
          $ref: '#/components/responses/Internal'
  /healthz:
    get:
      operationId: health
      security: []
      summary: The process answers.
      responses:
        '200':
          description: Alive.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
  /readyz:
    get:
      operationId: ready
      security: []
      summary: The process and its database answer (and, on PostgreSQL, the replica is caught up).
      responses:
        '200':
          description: Ready for planning requests.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Readiness'
        '503':
          description: |
            The database does not answer, or (PostgreSQL) this replica has not caught up with
            the shared table since its listener (re)connected (code `not_ready`, with
            `Retry-After` in the second case).
          headers:
            Retry-After:
              description: Seconds to wait before asking again.
              schema:
                type: integer
                minimum: 1
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Error'
  /metrics:
    get:
      operationId: metrics
      summary: Prometheus metrics.
      description: |
        Text exposition format 0.0.4. Series: `graspd_http_requests_total` and
        `graspd_http_request_duration_seconds` (by `route`, `method`, `status`),
        `graspd_queue_depth`, `graspd_in_flight`, `graspd_workers`, `graspd_queue_capacity`,
        `graspd_rejections_total` (by `reason`: `busy`, `deadline`, `client_gone`),
        `graspd_stage_duration_seconds` (by `stage`), `graspd_triplets_sampled_total`,
        `graspd_triplets_force_closure_total`, `graspd_triplets_collision_rejected_total`,
        `graspd_experience_hits_total`, `graspd_experience_misses_total`,
        `graspd_experience_stored_total`, `graspd_experience_entries`; on PostgreSQL also
        `graspd_replication_caught_up` (1 or 0), `graspd_replication_position` (the last
        change-log number applied here) and `graspd_replication_lag_seconds` (the largest
        delay from a commit to its application here in the last catch-up; while not caught
        up, the time since the listener was lost).
      responses:
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '200':
          description: The metrics.
          content:
            text/plain:
              schema:
                type: string
  /openapi.yaml:
    get:
      operationId: openapi
      security: []
      summary: This document.
      responses:
        '200':
          description: The OpenAPI document of the service.
          content:
            application/yaml:
              schema:
                type: string
  /viewer:
    get:
      operationId: viewer
      security: []
      summary: The browser viewer, built into the binary (no CDN; works offline).
      description: |
        A page that draws what graspd answers: drop a cloud file on it (or pick one) and it
        calls `POST /v1/grasp` or `POST /v1/analyze` with `include=mesh,parts`, then shows the
        points, the mesh (observed and completed surface told apart when the answer has
        `object.completion`), the parts, the support plane, the contacts with their friction
        cones, the hand at its pose, the candidates one by one and the numbers. Its
        experience tab pages through `GET /v1/experiences` and can delete an entry. When a
        request answers 401 the page asks for a key and keeps it in memory for the session.
        The page and its files are open; the routes it calls need their scopes.
      parameters:
        - name: experience
          in: query
          description: Open this experience entry (its triplet in the object's normalised frame, its numbers). Read by the page, not by the server, which serves the same page whatever it says; an id that is not an entry shows the page's error line.
          schema:
            type: string
      responses:
        '200':
          description: The page.
          content:
            text/html:
              schema:
                type: string
  /viewer/assets/{name}:
    get:
      operationId: viewerAsset
      security: []
      summary: A script, style sheet or licence file of the viewer (three.js 0.170.0 is vendored, MIT).
      parameters:
        - name: name
          in: path
          required: true
          schema:
            type: string
      responses:
        '200':
          description: The file.
          content:
            text/javascript:
              schema:
                type: string
            text/css:
              schema:
                type: string
            text/plain:
              schema:
                type: string
        '404':
          description: The viewer has no file of this name (`not_found`).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Error'
components:
  parameters:
    experienceId:
      name: id
      in: path
      required: true
      schema:
        type: integer
        minimum: 1
        maximum: 9223372036854775807
    hand:
      name: hand
      in: query
      description: |
        Hand to configure for the chosen contacts: `barrett` (three fingers, Algorithm 2),
        `parallel` (a two-finger parallel-jaw gripper on an antipodal pair, scored with soft
        contacts), `none` (contacts only). Without it, the gripper's kind decides (`barrett`
        without a gripper).
      schema:
        type: string
        enum: [barrett, parallel, none]
    gripper:
      name: gripper
      in: query
      description: |
        A gripper of the server's table: built in `barrett_bh8`, `franka_hand` (80 mm
        opening), `robotiq_2f85` (85 mm); more from the config file's `[grippers.NAME]`.
        Default `barrett_bh8`, or `franka_hand` with `hand=parallel`. An unknown name, or one
        whose kind does not fit `hand`, is a 422 naming `gripper`.
      schema:
        type: string
        minLength: 1
    contact:
      name: contact
      in: query
      description: |
        Contact model of three-finger grasps: `point` (the 8 cone edges) or `soft` (also the
        two torsion wrenches of a pad of the gripper's pad radius, γ = (2/3) μ r). Parallel
        grippers are always scored `soft`.
      schema:
        type: string
        enum: [point, soft]
        default: point
    candidates:
      name: candidates
      in: query
      description: |
        Distinct grasps to answer with (no two with all contacts within a pad radius of each
        other): `grasps[0]` is the search's answer (the same as with 1), the others follow
        by eps_L1, best first.
      schema:
        type: integer
        minimum: 1
        maximum: 50
        default: 1
    frameId:
      name: frame_id
      in: query
      description: Frame named in the headers of the `moveit` shape.
      schema:
        type: string
        minLength: 1
        maxLength: 256
        default: object
    graspInclude:
      name: include
      in: query
      description: Comma list of extras to return — `mesh`, `parts`, `descriptor` as for analyze, `moveit` (every candidate in the shape of `moveit_msgs/Grasp`) and `hand_solids` (every candidate's hand as the solids the collision check places).
      schema:
        type: string
        pattern: '^((mesh|parts|descriptor|moveit|hand_solids)(,(mesh|parts|descriptor|moveit|hand_solids))*)?$'
      example: moveit
    mu:
      name: mu
      in: query
      description: Coulomb friction coefficient (finite, >= 0).
      schema:
        type: number
        minimum: 0
        default: 1.0
    samples:
      name: samples
      in: query
      description: Contact triplets sampled at most (N of the paper's Algorithm 1).
      schema:
        type: integer
        minimum: 1
        maximum: 100000
        default: 400
    threshold:
      name: threshold
      in: query
      description: The quality a grasp is held to. With `stop=threshold` the search stops at the first grasp whose eps_L1 reaches it (`inf` never stops early); a grasp adapted from experience must reach 0.8 × min(this, the stored quality).
      schema:
        oneOf:
          - type: number
            minimum: 0
          - type: string
            enum: [inf]
        default: 0.15
    stop:
      name: stop
      in: query
      description: When the search stops. `samples` scores all N samples and answers the best refined grasp; `threshold` is the paper's rule, stopping at the first feasible grasp whose eps_L1 reaches `threshold`.
      schema:
        type: string
        enum: [samples, threshold]
        default: samples
    seed:
      name: seed
      in: query
      description: Seed of the random reduction (clouds over 10,000 points) and of the sampler; the same request and seed give the same answer.
      schema:
        type: integer
        minimum: 0
        maximum: 18446744073709551615
        default: 0
    learn:
      name: learn
      in: query
      description: Store what a search found (with force closure) in the experience table; the table is consulted either way.
      schema:
        type: boolean
        default: true
    include:
      name: include
      in: query
      description: Comma list of extras to return — `mesh` (the reconstructed mesh), `parts` (the part of every face), `descriptor` (the 49 Zernike norms).
      schema:
        type: string
        pattern: '^((mesh|parts|descriptor)(,(mesh|parts|descriptor))*)?$'
      example: mesh,parts
    viewpoint:
      name: viewpoint
      in: query
      description: |
        `x,y,z`: the sensor's origin (metres, the cloud's frame) of a body holding one view. A
        body with several views, or with its own viewpoint (JSON `viewpoint`, PCD `VIEWPOINT`,
        PLY `comment viewpoint x y z`), takes none here (`invalid_views`). A viewpoint makes
        the cloud a scene (see `Scene`).
      schema:
        type: string
        example: '-0.42,0.38,0.52'
    plane:
      name: plane
      in: query
      description: |
        `a,b,c,d`: the support plane a·x + b·y + c·z + d = 0, normal (a, b, c) nonzero and
        pointing to the object's side (it is normalised); instead of finding it. Makes the
        cloud a scene.
      schema:
        type: string
        example: '0,0,1,0'
    target:
      name: target
      in: query
      description: '`x,y,z`: a point near the object to grasp; the cluster nearest it is the target (default: the largest cluster).'
      schema:
        type: string
        example: '0,0,0.05'
  requestBodies:
    Cloud:
      required: true
      description: |
        A point cloud of one object, or one or more depth-camera views of a scene (an object on
        a table), metres. The format is chosen by `Content-Type`; non-finite
        points (the NaN of organised depth clouds, `null` in JSON) are dropped and counted.
        The body limit is the server's `--max-body-mb` (64 MiB by default).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/CloudJson'
        application/x-ply:
          description: Stanford PLY, ASCII or binary (either byte order); vertex properties `x y z` and optionally `nx ny nz`.
          schema:
            type: string
            format: binary
        model/ply:
          description: As `application/x-ply`.
          schema:
            type: string
            format: binary
        application/x-pcd:
          description: PCL's PCD, ASCII, binary or binary_compressed; fields `x y z` and optionally `normal_x normal_y normal_z`.
          schema:
            type: string
            format: binary
        text/plain:
          description: XYZ text, one `x y z [nx ny nz]` per line.
          schema:
            type: string
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: A token of `graspd keys create` (`gsk_<id>_<64 hex digits>`).
  responses:
    Unauthorized:
      description: |
        Auth is on and the token is missing (`missing_token`), not of graspd's shape
        (`malformed_token`), unknown (`unknown_token`), revoked (`revoked_key`) or expired
        (`expired_key`).
      headers:
        WWW-Authenticate:
          description: '`Bearer realm="graspd"`, with `error="invalid_token"` for a bad token.'
          schema:
            type: string
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    Forbidden:
      description: |
        The key lacks the scope the route needs (`missing_scope`), or `X-Robot-Id` names
        another robot than the one the key is bound to (`robot_mismatch`).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    TooManyRequests:
      description: The key is over its rate (`rate_limited`).
      headers:
        Retry-After:
          description: Seconds until the key's next request is let through.
          schema:
            type: integer
            minimum: 1
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    BadRequest:
      description: The body does not parse in the format its content type names (`malformed_cloud`), or could not be received (`body_read_failed`).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    RequestTimeout:
      description: The body did not arrive within the server's deadline (`body_timeout`); the request's place is given up.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    PayloadTooLarge:
      description: The body is larger than the server's limit (`body_too_large`); the server stops reading it.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    UnsupportedMediaType:
      description: Missing or unknown `Content-Type` (`unsupported_media_type`).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    Unprocessable:
      description: |
        A query parameter or header is unknown, repeated or out of range (`invalid_parameter`,
        with `parameter` naming it), a JSON body is not what the route takes (`invalid_body`),
        an import line is not an entry (`invalid_import`), or the cloud gives no object: `empty_cloud` (no finite point),
        `invalid_cloud`, `too_few_points`, `coplanar_points`, `no_surface`,
        `low_mesh_confidence` (under 0.90), `no_volume`. Scenes: `invalid_views` (views or
        viewpoints that do not match: a query viewpoint for several views, two viewpoints for
        one, a non-finite one), `no_object` (nothing left above the support plane),
        `object_truncated` (the target cluster touches the border of the cloud: the crop cut
        it), `viewpoint_behind` (a viewpoint on the far side of the support plane from the
        object).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    NotFound:
      description: No experience entry with this id (`experience_not_found`).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    Internal:
      description: A bug (`internal`); nothing stored was changed.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    Unavailable:
      description: |
        `overloaded`: every worker is busy and the queue is full (with `Retry-After`);
        `deadline_exceeded`: planning did not finish within the server's deadline and was
        cancelled; `cancelled`, `shutting_down`; `database_unavailable`: the database does
        not answer (a lost or refused connection; with `Retry-After`): nothing was stored, the
        request may be sent again.
      headers:
        Retry-After:
          description: Seconds to wait before retrying; sent with `overloaded` and `database_unavailable`.
          schema:
            type: integer
            minimum: 1
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
  schemas:
    Vec3:
      type: array
      items:
        type: number
      minItems: 3
      maxItems: 3
    Quaternion:
      description: Unit quaternion `[w, x, y, z]`.
      type: array
      items:
        type: number
      minItems: 4
      maxItems: 4
    CloudJson:
      description: One cloud (`points`, with its `viewpoint` when known), or several views of one scene in one frame (`views`).
      oneOf:
        - $ref: '#/components/schemas/ViewJson'
        - type: object
          required: [views]
          properties:
            views:
              type: array
              minItems: 1
              items:
                $ref: '#/components/schemas/ViewJson'
    ViewJson:
      type: object
      required: [points]
      properties:
        viewpoint:
          description: The sensor's origin, the cloud's frame (finite). Makes the cloud a scene.
          allOf:
            - $ref: '#/components/schemas/Vec3'
        points:
          type: array
          minItems: 1
          items:
            type: array
            items:
              type: [number, 'null']
            minItems: 3
            maxItems: 3
        normals:
          description: One outward normal per point. A point whose normal is NaN or zero is dropped with the non-finite ones while such points are at most 10 % of the cloud; beyond that the normals are ignored.
          type: array
          items:
            $ref: '#/components/schemas/Vec3'
    ErrorCode:
      type: string
      enum:
        - malformed_cloud
        - body_read_failed
        - body_too_large
        - body_timeout
        - unsupported_media_type
        - invalid_parameter
        - empty_cloud
        - invalid_cloud
        - too_few_points
        - coplanar_points
        - no_surface
        - low_mesh_confidence
        - no_volume
        - no_grasp
        - bad_grasp_parameters
        - overloaded
        - deadline_exceeded
        - cancelled
        - shutting_down
        - not_ready
        - database_unavailable
        - not_found
        - experience_not_found
        - invalid_body
        - invalid_import
        - invalid_views
        - no_object
        - object_truncated
        - viewpoint_behind
        - method_not_allowed
        - internal
        - missing_token
        - malformed_token
        - unknown_token
        - revoked_key
        - expired_key
        - missing_scope
        - robot_mismatch
        - rate_limited
        - key_store_unavailable
    Error:
      type: object
      required: [error]
      additionalProperties: false
      properties:
        error:
          type: object
          required: [code, message]
          additionalProperties: false
          properties:
            code:
              $ref: '#/components/schemas/ErrorCode'
            message:
              type: string
            parameter:
              description: The query parameter at fault (with `invalid_parameter`).
              type: string
    Health:
      type: object
      required: [status]
      properties:
        status:
          const: ok
    Readiness:
      type: object
      required: [status, database_created, migrations]
      additionalProperties: false
      properties:
        status:
          const: ready
        database_created:
          description: When the database was created, UTC.
          type: string
        migrations:
          description: Migrations applied.
          type: integer
          minimum: 1
        database:
          description: Where the experience table is kept.
          enum: [sqlite, postgres]
        replication:
          description: PostgreSQL only; where this replica stands in the shared table's change log.
          type: object
          required: [caught_up, position, lag_seconds]
          additionalProperties: false
          properties:
            caught_up:
              description: The listener is connected and every change committed before the last catch-up is applied.
              type: boolean
            position:
              description: The last change-log number applied to this replica's index.
              type: integer
              minimum: 0
            lag_seconds:
              description: Largest delay from a commit to its application here in the last catch-up.
              type: number
              minimum: 0
    Timings:
      description: Milliseconds per pipeline stage, and `total`.
      type: object
      required: [total]
      additionalProperties:
        type: number
        minimum: 0
    ObjectFields:
      description: The object's measures, shared by `AnalyzeResponse` and `GraspResponse.object`.
      type: object
      required: [volume, center_of_mass, principal_axes, surface_area, hull_volume, convexity, mesh_confidence, supported_area, warnings, parts, convexity_gain, points_in, points_used, normals]
      properties:
        volume:
          description: m³, of the reconstructed closed mesh.
          type: number
          exclusiveMinimum: 0
        center_of_mass:
          $ref: '#/components/schemas/Vec3'
        principal_axes:
          description: Three unit vectors (rows), right-handed, in the order of ascending principal moment.
          type: array
          items:
            $ref: '#/components/schemas/Vec3'
          minItems: 3
          maxItems: 3
        surface_area:
          description: m².
          type: number
          exclusiveMinimum: 0
        hull_volume:
          description: m³, of the object's convex hull — the cleaned cloud's hull, widened by the samples' tangent planes when the cloud has normals (the hull of samples cuts off every corner and cap between them); the mesh's hull for a noisy cloud.
          type: number
          exclusiveMinimum: 0
        convexity:
          description: volume / hull_volume.
          type: number
          minimum: 0
          maximum: 1
        mesh_confidence:
          description: Fraction of the input points the mesh represents; meshes under 0.90 are refused.
          type: number
          minimum: 0
          maximum: 1
        supported_area:
          description: Fraction of the mesh's area on faces whose centre lies within 5 point spacings of a point. Meshes with more than 15 % unsupported are refused (`low_mesh_confidence`), but a scene's completed mesh, whose unseen side `observed_fraction` reports.
          type: number
          minimum: 0
          maximum: 1
        thin_wall_points:
          description: "For a cloud with normals only: the fraction of its points that have, within 1.5 sample spacings, a point behind them whose normal is opposite (both faces of a wall thinner than the mesh can resolve). From 0.1 on, `warnings` says that the volume may be off."
          type: number
          minimum: 0
          maximum: 1
        warnings:
          description: What the measures rest on that may be wrong (walls thinner than the sampling); empty when nothing is known to be.
          type: array
          items:
            type: string
        parts:
          description: Parts of the segmentation (1 when the object was not segmented).
          type: integer
          minimum: 1
        convexity_gain:
          description: Convexity of the decomposition (Σ part volumes / Σ part hull volumes) minus the object's; 0 when it was not segmented.
          type: number
        points_in:
          description: Points the body held, non-finite ones (and ones dropped for an unusable normal) included.
          type: integer
          minimum: 0
        points_used:
          description: Points used after random reduction and denoising.
          type: integer
          minimum: 0
        normals:
          description: >-
            What the analysis made of the cloud's normals, checked against its convex hull (at
            a hull vertex the outward normal points out of the hull): `given`, used as they
            came; `flipped`, given facing inward (as PCL turns them toward a viewpoint inside
            the object) and turned around; `estimated`, none given, or given with mixed signs
            (or too many NaN or zero) and ignored, so the analysis estimated and oriented its
            own.
          type: string
          enum: [given, flipped, estimated]
        completion:
          description: |
            A scene's object only: what completed the side the cameras did not see before the
            mesh was made. `none`: nothing (the mesh closes the unseen side by itself);
            `symmetry`: mirrored about a plane perpendicular to the table; `extrusion`: the
            observed surface extruded along the view rays to the table; `views`: several views
            merged.
          type: string
          enum: [none, symmetry, extrusion, views]
        observed_fraction:
          description: "A scene's object only: the fraction of the mesh's area within the measured points' noise of a measured point (tolerance: their spacing plus twice their noise, as the completion measures them)."
          type: number
          minimum: 0
          maximum: 1
    Scene:
      description: |
        The cloud was a scene: a viewpoint or a plane was given, or it had several views (a
        cloud that declares none of these is analysed as one whole object). The
        plane's points and everything below it were removed, the rest clustered; the target
        was analysed; the plane and the other clusters are obstacles for the hand.
      type: object
      required: [support_plane, plane_given, points_on_plane, noise, clusters, target_cluster, viewpoints_known, warnings]
      additionalProperties: false
      properties:
        support_plane:
          description: '[a, b, c, d], unit normal toward the object.'
          type: array
          items:
            type: number
          minItems: 4
          maxItems: 4
        plane_given:
          type: boolean
        points_on_plane:
          description: Returns within the plane's band (3 measured deviations).
          type: integer
          minimum: 0
        noise:
          description: Deviation of the plane's points from it (1.4826 × median absolute residual), metres.
          type: number
          minimum: 0
        clusters:
          description: Clusters above the plane, largest first (flying pixels' tiny clusters dropped).
          type: array
          items:
            type: object
            required: [points, center, extent]
            additionalProperties: false
            properties:
              points:
                type: integer
                minimum: 1
              center:
                $ref: '#/components/schemas/Vec3'
              extent:
                description: Axis-aligned size, metres.
                allOf:
                  - $ref: '#/components/schemas/Vec3'
        target_cluster:
          description: Index in `clusters` of the object analysed and grasped.
          type: integer
          minimum: 0
        viewpoints_known:
          description: Every view came with its sensor origin; when false the answer says so in `warnings`.
          type: boolean
        warnings:
          description: What the answer rests on that the cameras did not see (unknown viewpoint, unobserved surface, contacts on completed surface, no grasp clear of the table).
          type: array
          items:
            type: string
    Mesh:
      type: object
      required: [vertices, faces]
      additionalProperties: false
      properties:
        vertices:
          type: array
          items:
            $ref: '#/components/schemas/Vec3'
        faces:
          description: Vertex index triples, counter-clockwise seen from outside.
          type: array
          items:
            type: array
            items:
              type: integer
              minimum: 0
            minItems: 3
            maxItems: 3
    Extras:
      description: Present when `include` asks for them.
      type: object
      properties:
        mesh:
          $ref: '#/components/schemas/Mesh'
        part_of_face:
          description: Index of the part every face belongs to (into `part_measures`).
          type: array
          items:
            type: integer
            minimum: 0
        part_measures:
          description: The parts of the segmentation, largest volume first (one, the whole, for a simple object).
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/PartMeasures'

        descriptor:
          description: The 49 rotation-invariant 3-D Zernike norms F_nl, ordered by n then l.
          type: array
          items:
            type: number
          minItems: 49
          maxItems: 49
    PartMeasures:
      type: object
      required: [volume, center_of_mass, hull_volume, convexity, faces]
      additionalProperties: false
      properties:
        volume:
          description: m³, of the closed part.
          type: number
        center_of_mass:
          $ref: '#/components/schemas/Vec3'
        hull_volume:
          description: m³.
          type: number
        convexity:
          type: number
          minimum: 0
          maximum: 1
        faces:
          description: Faces of the object mesh in the part.
          type: integer
          minimum: 0
    AnalyzeResponse:
      allOf:
        - $ref: '#/components/schemas/ObjectFields'
        - $ref: '#/components/schemas/Extras'
        - type: object
          required: [timings_ms]
          properties:
            timings_ms:
              $ref: '#/components/schemas/Timings'
            scene:
              $ref: '#/components/schemas/Scene'
      unevaluatedProperties: false
    Object:
      allOf:
        - $ref: '#/components/schemas/ObjectFields'
      unevaluatedProperties: false
    Contact:
      type: object
      required: [position, normal]
      additionalProperties: false
      properties:
        position:
          $ref: '#/components/schemas/Vec3'
        normal:
          description: Outward unit surface normal.
          allOf:
            - $ref: '#/components/schemas/Vec3'
        observed:
          description: "A scene's grasp only: the contact lies on surface a camera saw: within the tolerance of `observed_fraction` of a measured point and, when every view's viewpoint is known, facing one of them. False on completed surface, and on the unseen side of a silhouette near its rim's points."
          type: boolean
    Hand:
      type: object
      required: [kind, position, orientation, collision_free]
      additionalProperties: false
      properties:
        kind:
          type: string
          enum: [barrett, parallel]
        position:
          description: Centre of the palm surface.
          allOf:
            - $ref: '#/components/schemas/Vec3'
        orientation:
          description: Palm frame (z towards the object; barrett x towards the thumb; parallel y the closing direction, finger 1 to finger 2).
          allOf:
            - $ref: '#/components/schemas/Quaternion'
        spread:
          description: Spread angle, radians (barrett only).
          type: number
        extension:
          description: Finger extension, metres (barrett only).
          type: number
        collision_free:
          description: No part of the hand model intersects the object.
          type: boolean
    HandSolid:
      description: >-
        One solid of a hand's collision model. `role`: `palm` and `finger` at the grasp,
        `approach` the volume the open hand sweeps from the pre-grasp standoff to the grasp.
        A Barrett hand is a palm cylinder and two capsules a finger; a parallel gripper is
        boxes (each finger's outline, the palm, and the swept ones).
      oneOf:
        - type: object
          required: [shape, role, center, orientation, half_extents]
          additionalProperties: false
          properties:
            shape:
              const: box
            role:
              $ref: '#/components/schemas/HandSolidRole'
            center:
              $ref: '#/components/schemas/Vec3'
            orientation:
              $ref: '#/components/schemas/Quaternion'
            half_extents:
              $ref: '#/components/schemas/Vec3'
        - type: object
          required: [shape, role, center, axis, radius, half_height]
          additionalProperties: false
          properties:
            shape:
              const: cylinder
            role:
              $ref: '#/components/schemas/HandSolidRole'
            center:
              $ref: '#/components/schemas/Vec3'
            axis:
              description: Unit vector of the cylinder's axis; the solid reaches `half_height` either side of `center` along it.
              allOf:
                - $ref: '#/components/schemas/Vec3'
            radius:
              type: number
              exclusiveMinimum: 0
            half_height:
              type: number
              exclusiveMinimum: 0
        - type: object
          required: [shape, role, a, b, radius]
          additionalProperties: false
          properties:
            shape:
              const: capsule
            role:
              $ref: '#/components/schemas/HandSolidRole'
            a:
              $ref: '#/components/schemas/Vec3'
            b:
              $ref: '#/components/schemas/Vec3'
            radius:
              description: The solid is every point within `radius` of the segment from `a` to `b`.
              type: number
              exclusiveMinimum: 0
    HandSolidRole:
      type: string
      enum: [palm, finger, approach]
    Grasp:
      type: object
      required: [contacts, quality, force_closure, center_of_mass, torque_radius, hand, approach, pre_grasp_distance, contact_model, pad_radius, robustness]
      additionalProperties: false
      properties:
        contacts:
          description: Three contacts, finger 0 the thumb (three-finger hands); or two, finger 1 then finger 2 along the closing direction (parallel).
          type: array
          items:
            $ref: '#/components/schemas/Contact'
          minItems: 2
          maxItems: 3
        approach:
          description: Unit vector the hand moves along to reach the grasp (the palm's z), pointing into the object; `null` without a hand.
          oneOf:
            - $ref: '#/components/schemas/Vec3'
            - type: 'null'
        pre_grasp_distance:
          description: Standoff along `approach` before closing, metres; `null` without a hand.
          type: [number, 'null']
        width:
          description: Distance between the two contacts, metres (parallel grippers only); within the gripper's opening.
          type: number
        contact_model:
          description: How `quality` models the fingers.
          type: string
          enum: [point, soft]
        pad_radius:
          description: Pad radius r of the soft-contact model, metres (γ = (2/3) μ r); also the distance within which two candidates' contacts count as the same.
          type: number
          minimum: 0
        quality:
          description: eps_L1 (Ferrari-Canny), 0 without force closure.
          type: number
          minimum: 0
        force_closure:
          type: boolean
        center_of_mass:
          description: The centre c the torques are taken about.
          allOf:
            - $ref: '#/components/schemas/Vec3'
        torque_radius:
          description: ρ, the largest distance from c to a mesh vertex, metres.
          type: number
          exclusiveMinimum: 0
        hand:
          description: '`null` with `hand=none`, or when the triplet is collinear.'
          oneOf:
            - $ref: '#/components/schemas/Hand'
            - type: 'null'
        robustness:
          description: '`null` only where nothing scored it.'
          oneOf:
            - $ref: '#/components/schemas/Robustness'
            - type: 'null'
        warnings:
          description: What may make the grasp fail. "may slip" when its force closure is lost under the 2 mm / 5° perturbations of `robustness`. "weak" when its eps_L1 is under 0.05, with the total finger force it needs in multiples of the object's weight. Empty when neither holds.
          type: array
          items:
            type: string
    Robustness:
      description: |
        How well the grasp's force closure survives the errors of a real mesh and hand: eps_L1
        computed again with every contact moved in its tangent plane by `displacement` and its
        normal turned by `normal_tilt`, in `trials` fixed patterns (docs/method.md, *Robustness*).
      type: object
      required: [min_quality, force_closure_kept, displacement, normal_tilt, trials]
      additionalProperties: false
      properties:
        min_quality:
          description: The smallest eps_L1 of the perturbed grasps (0 when one loses force closure).
          type: number
          minimum: 0
        force_closure_kept:
          description: Every perturbed grasp keeps force closure.
          type: boolean
        displacement:
          description: Metres each contact was moved.
          type: number
          minimum: 0
        normal_tilt:
          description: Radians each normal was turned.
          type: number
          minimum: 0
        trials:
          type: integer
          minimum: 0
    GraspResponse:
      allOf:
        - $ref: '#/components/schemas/Extras'
        - type: object
          required: [case, source, experience_id, stored, grasp, grasps, candidates, gripper, object, timings_ms]
          properties:
            case:
              type: string
              enum: [known, unknown_simple, unknown_complex]
            source:
              type: string
              enum: [experience, search]
            experience_id:
              description: |
                The entry a known object's grasp was adapted from, or the entry this search is
                stored as (a new one, or an equal one already there); `null` when nothing was
                stored (`learn=false`, or no force closure).
              type: [integer, 'null']
            stored:
              description: This request added the entry `experience_id` to the table.
              type: boolean
            grasp:
              $ref: '#/components/schemas/Grasp'
            grasps:
              description: Up to `candidates` distinct grasps; `grasps[0]` equals `grasp`, the others follow by eps_L1, best first.
              type: array
              minItems: 1
              maxItems: 50
              items:
                $ref: '#/components/schemas/Grasp'
            candidates:
              description: Candidates asked for and found (fewer when the search had no more distinct force-closure grasps with a feasible hand, or the grasp came from experience).
              type: object
              required: [requested, found]
              additionalProperties: false
              properties:
                requested:
                  type: integer
                  minimum: 1
                found:
                  type: integer
                  minimum: 1
            gripper:
              description: The gripper planned for.
              type: string
            moveit:
              description: With `include=moveit`, every candidate that has a hand, in the shape of `moveit_msgs/Grasp`.
              type: array
              items:
                $ref: '#/components/schemas/MoveitGrasp'
            hand_solids:
              description: With `include=hand_solids`, each candidate's hand (in the order of `grasps`) as the solids the collision check places, in the cloud's frame; `null` for a candidate without a hand.
              type: array
              items:
                oneOf:
                  - type: 'null'
                  - type: array
                    minItems: 1
                    items:
                      $ref: '#/components/schemas/HandSolid'
            object:
              $ref: '#/components/schemas/Object'
            timings_ms:
              $ref: '#/components/schemas/Timings'
            scene:
              $ref: '#/components/schemas/Scene'
      unevaluatedProperties: false
    MoveitHeader:
      type: object
      required: [frame_id]
      additionalProperties: false
      properties:
        frame_id:
          description: The request's `frame_id` (default `object`).
          type: string
    MoveitVector3:
      type: object
      required: [x, y, z]
      additionalProperties: false
      properties:
        x: {type: number}
        y: {type: number}
        z: {type: number}
    MoveitTranslation:
      type: object
      required: [direction, desired_distance, min_distance]
      additionalProperties: false
      properties:
        direction:
          type: object
          required: [header, vector]
          additionalProperties: false
          properties:
            header:
              $ref: '#/components/schemas/MoveitHeader'
            vector:
              $ref: '#/components/schemas/MoveitVector3'
        desired_distance:
          type: number
          minimum: 0
        min_distance:
          type: number
          minimum: 0
    MoveitPosture:
      type: object
      required: [joint_names, points]
      additionalProperties: false
      properties:
        joint_names:
          type: array
          items: {type: string}
        points:
          description: One point (the posture), empty for a gripper whose joints do not follow an opening (barrett_bh8).
          type: array
          items:
            type: object
            required: [positions]
            additionalProperties: false
            properties:
              positions:
                type: array
                items: {type: number}
    MoveitGrasp:
      description: |
        `moveit_msgs/Grasp`: `grasp_pose` is the hand frame (palm surface centre, z the
        approach); `pre_grasp_approach` along the approach and `post_grasp_retreat` against
        it, `desired_distance` = `pre_grasp_distance`, `min_distance` half of it; postures open
        (`pre_grasp_posture`) and closed to the grasp's width (`grasp_posture`) through the
        gripper's joint map; quaternions {x, y, z, w} as ROS writes them.
      type: object
      required: [id, pre_grasp_posture, grasp_posture, grasp_pose, grasp_quality, pre_grasp_approach, post_grasp_retreat, max_contact_force, allowed_touch_objects]
      additionalProperties: false
      properties:
        id:
          type: string
        pre_grasp_posture:
          $ref: '#/components/schemas/MoveitPosture'
        grasp_posture:
          $ref: '#/components/schemas/MoveitPosture'
        grasp_pose:
          type: object
          required: [header, pose]
          additionalProperties: false
          properties:
            header:
              $ref: '#/components/schemas/MoveitHeader'
            pose:
              type: object
              required: [position, orientation]
              additionalProperties: false
              properties:
                position:
                  $ref: '#/components/schemas/MoveitVector3'
                orientation:
                  type: object
                  required: [x, y, z, w]
                  additionalProperties: false
                  properties:
                    x: {type: number}
                    y: {type: number}
                    z: {type: number}
                    w: {type: number}
        grasp_quality:
          type: number
        pre_grasp_approach:
          $ref: '#/components/schemas/MoveitTranslation'
        post_grasp_retreat:
          $ref: '#/components/schemas/MoveitTranslation'
        max_contact_force:
          description: 0, MoveIt's "no limit given".
          type: number
        allowed_touch_objects:
          type: array
          items: {type: string}
    ExperienceContact:
      description: A contact in the object's normalised frame (positions in units of volume^1/3 along the principal axes from the centre of mass; unit normals on the same axes).
      type: object
      required: [position, normal]
      additionalProperties: false
      properties:
        position:
          $ref: '#/components/schemas/Vec3'
        normal:
          $ref: '#/components/schemas/Vec3'
    Experience:
      description: One entry of the experience table (paper VI; hand-independent).
      type: object
      required: [id, content_hash, robot_id, created_at, successes, failures, descriptor, volume, center_of_mass, principal_axes, contacts, quality, mu, planned_as, gripper]
      properties:
        id:
          type: integer
        content_hash:
          description: SHA-256 of the content (every number's IEEE-754 bits, then `planned_as`, then — for a gripper other than `barrett_bh8` — `/` and the gripper), lowercase hex.
          type: string
          pattern: '^[0-9a-f]{64}$'
        robot_id:
          type: [string, 'null']
        created_at:
          description: RFC 3339, UTC.
          type: string
        successes:
          type: integer
          minimum: 0
        failures:
          type: integer
          minimum: 0
        failure_reporters:
          description: |
            Distinct reporters of the failures (a robot a key is bound to, or an unbound key),
            2 at most; an admin's failure counts 2. The entry is passed over only at 2.
          type: integer
          minimum: 0
          maximum: 2
        descriptor:
          description: The 49 Zernike invariants of the object.
          type: array
          items:
            type: number
          minItems: 49
          maxItems: 49
        volume:
          type: number
          exclusiveMinimum: 0
        center_of_mass:
          $ref: '#/components/schemas/Vec3'
        principal_axes:
          type: array
          items:
            $ref: '#/components/schemas/Vec3'
          minItems: 3
          maxItems: 3
        contacts:
          type: array
          items:
            $ref: '#/components/schemas/ExperienceContact'
          minItems: 3
          maxItems: 3
        quality:
          type: number
          minimum: 0
        mu:
          type: number
          minimum: 0
        planned_as:
          type: string
          enum: [unknown_simple, unknown_complex]
        gripper:
          description: The gripper the grasp was planned for; served only to requests for the same gripper. An imported line without it is `barrett_bh8`.
          type: string
          minLength: 1
          maxLength: 64
        reliability:
          type: object
          required: [success_probability, passed_over]
          additionalProperties: false
          properties:
            success_probability:
              description: Posterior mean of Beta(2 + successes, 1 + failures).
              type: number
            passed_over:
              type: boolean
      additionalProperties: false
    ImportLine:
      description: |
        An entry to import: the content of an `Experience`, with the table's fields optional
        (`id` and `reliability` are ignored, as any field not named here). Checked beyond
        what a schema can say: the principal axes orthonormal and right-handed, the contact
        normals of unit length (within 1e-6), and a given `content_hash` equal to the
        content's; otherwise `invalid_import`.
      type: object
      required: [descriptor, volume, center_of_mass, principal_axes, contacts, quality, mu, planned_as]
      properties:
        content_hash:
          description: Checked against the content when given; empty or absent, computed.
          type: string
          pattern: '^([0-9a-f]{64})?$'
        robot_id:
          type: [string, 'null']
        created_at:
          description: RFC 3339, UTC; absent or `null`, the time of the import.
          type: [string, 'null']
        successes:
          type: integer
          minimum: 0
          maximum: 4294967295
        failures:
          type: integer
          minimum: 0
          maximum: 4294967295
        descriptor:
          type: array
          items:
            type: number
          minItems: 49
          maxItems: 49
        volume:
          type: number
          exclusiveMinimum: 0
        center_of_mass:
          $ref: '#/components/schemas/Vec3'
        principal_axes:
          type: array
          items:
            $ref: '#/components/schemas/Vec3'
          minItems: 3
          maxItems: 3
        contacts:
          type: array
          items:
            $ref: '#/components/schemas/ExperienceContact'
          minItems: 3
          maxItems: 3
        quality:
          type: number
          minimum: 0
        mu:
          type: number
          minimum: 0
        planned_as:
          type: string
          enum: [unknown_simple, unknown_complex]
        gripper:
          type: string
          minLength: 1
          maxLength: 64
    ExperiencePage:
      type: object
      required: [experiences, next_after]
      additionalProperties: false
      properties:
        experiences:
          type: array
          items:
            $ref: '#/components/schemas/Experience'
        next_after:
          description: Pass as `after` for the next page; `null` on the last page.
          type: [integer, 'null']
    ImportReport:
      type: object
      required: [imported, already_present, ids]
      additionalProperties: false
      properties:
        imported:
          type: integer
        already_present:
          type: integer
        ids:
          description: The id here of every line's entry, in order.
          type: array
          items:
            type: integer
    AuditEvent:
      type: object
      required: [id, at, action, key_id, robot_id, target, detail]
      additionalProperties: false
      properties:
        id:
          type: integer
          minimum: 1
        at:
          description: RFC 3339, UTC, milliseconds.
          type: string
        action:
          type: string
          enum: [experience.delete, experience.import, experience.passed_over, key.create, key.revoke]
        key_id:
          description: The acting key; null with auth off or from the command line.
          type: [integer, 'null']
        robot_id:
          type: [string, 'null']
        target:
          description: What was acted on (`experience/12`, `key/3`, `experience` for an import).
          type: [string, 'null']
        detail:
          type: object
    AuditPage:
      type: object
      required: [events, next_after]
      additionalProperties: false
      properties:
        events:
          type: array
          items:
            $ref: '#/components/schemas/AuditEvent'
        next_after:
          description: Pass as `after` for the next page; `null` on the last page.
          type: [integer, 'null']
