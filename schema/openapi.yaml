openapi: 3.0.3
info:
  title: woundtract service (wtd)
  version: 0.1.0
  description: |
    Submit a penetration or stress-wave case as JSON, poll the job, fetch its result, the
    result's sections in several formats, and the provenance of the result. Job resources
    follow OGC API - Processes (statusInfo, status words accepted|running|succeeded|failed|
    dismissed). Every error is {"error": {"code", "message", "path"}}. POST and DELETE need
    `Authorization: Bearer TOKEN` when the server was started with --token-file.
    This file is served at /v1/openapi.yaml; tests/service/test_openapi.sh checks that its
    paths and methods are exactly the routes of the server.
servers:
  - url: http://127.0.0.1:8080
paths:
  /healthz:
    get:
      summary: The process is alive.
      responses:
        "200": {description: alive, content: {application/json: {schema: {type: object}}}}
  /readyz:
    get:
      summary: The store takes a write and the workers are alive.
      responses:
        "200": {description: ready, content: {application/json: {schema: {type: object}}}}
        "503": {$ref: "#/components/responses/Unavailable"}
  /metrics:
    get:
      summary: Prometheus text format - jobs by status, queue length, job durations, HTTP responses by code.
      responses:
        "200": {description: metrics, content: {text/plain: {schema: {type: string}}}}
  /v1/openapi.yaml:
    get:
      summary: This description.
      responses:
        "200": {description: OpenAPI 3 document, content: {application/yaml: {schema: {type: string}}}}
  /v1/materials:
    get:
      summary: The material library - every entry with its properties in SI, their sources and bases.
      responses:
        "200":
          description: the library
          content: {application/json: {schema: {type: object, properties: {materials: {type: array, items: {type: object}}}}}}
  /v1/materials/{name}:
    parameters:
      - {name: name, in: path, required: true, schema: {type: string, pattern: "^[A-Za-z0-9._-]+$"}}
    get:
      summary: One library entry.
      responses:
        "200": {description: the entry, content: {application/json: {schema: {type: object}}}}
        "404": {$ref: "#/components/responses/Error"}
  /v1/calibrations:
    post:
      summary: Fit the retardation law to penetration data, synchronously (as `wt calibrate`).
      description: |
        The body is a CSV table (text/csv; columns named quantity_unit - velocity_fps or
        velocity_mps, depth_in or depth_m, optionally diameter_in and mass_g; rows chosen with
        ?select=col=val,...) or the JSON document {"csv": "...", "select": "col=val,..."}. The
        answer holds alpha_mps2, beta_per_s, gamma_per_m, rms_residual_m and the covariance.
      security: [{}, {bearer: []}]
      parameters:
        - {name: select, in: query, required: false, schema: {type: string}}
      requestBody:
        required: true
        content:
          text/csv: {schema: {type: string}}
          application/json:
            schema: {type: object, required: [csv], properties: {csv: {type: string}, select: {type: string}}}
      responses:
        "200": {description: the fit, content: {application/json: {schema: {type: object}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/jobs:
    post:
      summary: Submit a case.
      description: |
        The case is validated and resolved (SI units, defaults filled). Its job is named by the
        SHA-256 of the canonical resolved case and the solver version: submitting a case whose
        live job (accepted, running or succeeded) exists returns that job with 200. An
        Idempotency-Key (draft-ietf-httpapi-idempotency-key-header) used again with the same
        body returns the same job (200); with another body it is refused (422); while the first
        request with that key is still being processed, 409. 201 is sent once the job is stored
        durably.
      security: [{}, {bearer: []}]
      parameters:
        - {name: Idempotency-Key, in: header, required: false, schema: {type: string, maxLength: 255}}
      requestBody:
        required: true
        content:
          application/json: {schema: {$ref: "#/components/schemas/Case"}}
      responses:
        "201":
          description: job created
          headers: {Location: {schema: {type: string}, description: /v1/jobs/ID}}
          content: {application/json: {schema: {$ref: "#/components/schemas/StatusInfo"}}}
        "200":
          description: the existing job of this case (or of this Idempotency-Key)
          headers: {Location: {schema: {type: string}}}
          content: {application/json: {schema: {$ref: "#/components/schemas/StatusInfo"}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "429": {$ref: "#/components/responses/Unavailable"}
        "503": {$ref: "#/components/responses/Unavailable"}
    get:
      summary: List jobs in id order, a page at a time.
      parameters:
        - {name: status, in: query, schema: {type: string, enum: [accepted, running, succeeded, failed, dismissed]}}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 50}}
        - {name: after, in: query, description: list jobs with an id above this one, schema: {type: string}}
        - {name: study, in: query, description: the member jobs of this study (not with status), schema: {type: string}}
      responses:
        "200":
          description: a page; links has rel=next when more may follow
          content:
            application/json:
              schema:
                type: object
                properties:
                  jobs: {type: array, items: {$ref: "#/components/schemas/StatusInfo"}}
                  links: {type: array, items: {$ref: "#/components/schemas/Link"}}
        "400": {$ref: "#/components/responses/Error"}
  /v1/jobs/{jobId}:
    parameters: [{$ref: "#/components/parameters/jobId"}]
    get:
      summary: Status of a job.
      responses:
        "200": {description: status, content: {application/json: {schema: {$ref: "#/components/schemas/StatusInfo"}}}}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      summary: Dismiss a job - takes a queued job out of the queue, cancels a running one.
      security: [{}, {bearer: []}]
      responses:
        "200": {description: dismissed, content: {application/json: {schema: {$ref: "#/components/schemas/StatusInfo"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Unavailable"}
  /v1/jobs/{jobId}/results:
    parameters: [{$ref: "#/components/parameters/jobId"}]
    get:
      summary: The whole result document, as `wt run` prints it.
      responses:
        "200": {description: result, content: {application/json: {schema: {type: object}}}}
        "404": {$ref: "#/components/responses/Error"}
  /v1/jobs/{jobId}/provenance:
    parameters: [{$ref: "#/components/parameters/jobId"}]
    get:
      summary: What produced the result - solver version, commit and build flags, library versions, case hash and resolved case, tolerances, counters, times, host.
      responses:
        "200": {description: provenance, content: {application/json: {schema: {type: object}}}}
        "404": {$ref: "#/components/responses/Error"}
  /v1/jobs/{jobId}/summary:
    parameters:
      - {$ref: "#/components/parameters/jobId"}
      - {name: units, in: query, required: false, schema: {type: string, enum: [si, imperial], default: si}}
    get:
      summary: A short human summary of the result (as `wt run --summary`), 4 significant digits, SI or imperial units.
      responses:
        "200": {description: the summary, content: {text/plain: {schema: {type: string}}}}
        "400": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/jobs/{jobId}/{output}:
    parameters:
      - {$ref: "#/components/parameters/jobId"}
      - name: output
        in: path
        required: true
        description: |
          A section of the result - penetration, body, trajectory, tract, strain, bleeding,
          waves - optionally with a format extension: .json (the default; the same object as
          that key of the result), .csv, .vtk, .stl, .pulse, .biogears, .tar, as the solver's
          exporter defines them for the section (json and csv: every section; vtk: trajectory,
          tract, strain; stl: tract; pulse and biogears: bleeding; tar: tract, trajectory).
          VTK for ParaView: tract.vtk is the permanent tract tube (point data r_permanent_m,
          r_temporary_max_m, r_damage_m, r_initial_m, material, the wall strains), strain.vtk
          the cylinders at the strain offsets coloured by max_principal; tract.tar (the
          temporary cavity over time: cavity.pvd and cavity_NNNN.vtp) and trajectory.tar (the
          projectile's surface along its path: projectile.pvd and projectile_NNNN.vtp; needs
          the body section) are time series, a POSIX tar archive of a .pvd collection and its
          XML PolyData frames, times in s from first contact. Exports are made from the stored
          result. tests/service/test_outputs.sh fetches every section x format of this pattern.
        schema: {type: string, pattern: "^(penetration|body|trajectory|tract|strain|bleeding|waves)(\\.(json|csv|vtk|stl|pulse|biogears|tar))?$"}
    get:
      summary: One output of a succeeded job.
      responses:
        "200":
          description: the output
          content:
            application/json: {schema: {type: object}}
            text/csv: {schema: {type: string}}
            application/octet-stream: {schema: {type: string, format: binary}}
            application/x-tar: {schema: {type: string, format: binary}}
        "404":
          description: |
            error.code says which: not-found (no such job, or a name outside the pattern),
            result-not-ready (the job has not succeeded), no-such-output (the case did not ask
            for the section), format-unsupported (the format is not defined for the section),
            no-data (the section is there but empty - a tract without penetration has no tube
            or rows; its JSON, with "reason", is always served).
          content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
  /v1/studies:
    post:
      summary: Submit a study (schema/study.schema.json).
      description: |
        The study is validated (errors name the field by JSON pointer from the study's root, e.g.
        /variables/0/path), stored durably, and expanded lazily into member jobs on the normal
        queue. The same document and solver version name the same live study (200). An
        Idempotency-Key used again with the same document returns the study that key made (200,
        even once dismissed); with another document it is refused (422 idempotency-key-reused);
        while the first request with that key is still being processed, 409.
      security: [{}, {bearer: []}]
      parameters:
        - {name: Idempotency-Key, in: header, required: false, schema: {type: string, maxLength: 255}}
      requestBody:
        required: true
        content:
          application/json: {schema: {type: object}}
      responses:
        "201":
          description: study created
          headers: {Location: {schema: {type: string}, description: /v1/studies/ID}}
          content: {application/json: {schema: {$ref: "#/components/schemas/StudyStatus"}}}
        "200":
          description: the live study of this document (or the study of this Idempotency-Key)
          content: {application/json: {schema: {$ref: "#/components/schemas/StudyStatus"}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "503": {$ref: "#/components/responses/Unavailable"}
    get:
      summary: List the studies.
      responses:
        "200":
          description: the studies, oldest first
          content:
            application/json:
              schema: {type: object, properties: {studies: {type: array, items: {$ref: "#/components/schemas/StudyStatus"}}}}
  /v1/studies/{studyId}:
    parameters: [{$ref: "#/components/parameters/studyId"}]
    get:
      summary: Status of a study - members by status and progress.
      responses:
        "200": {description: status, content: {application/json: {schema: {$ref: "#/components/schemas/StudyStatus"}}}}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      summary: Dismiss a study - no member is submitted any more and the members not done are dismissed.
      security: [{}, {bearer: []}]
      responses:
        "200": {description: status, content: {application/json: {schema: {$ref: "#/components/schemas/StudyStatus"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/studies/{studyId}/table.csv:
    parameters: [{$ref: "#/components/parameters/studyId"}]
    get:
      summary: The member table - member, job, status, each input (SI), each response.
      responses:
        "200": {description: one row a member, content: {text/csv: {schema: {type: string}}}}
        "404": {$ref: "#/components/responses/Error"}
  /v1/studies/{studyId}/analysis:
    parameters: [{$ref: "#/components/parameters/studyId"}]
    get:
      summary: The analyses so far, in the order asked (the object `wt study` prints).
      description: |
        Each analysis has its kind and numbers, or an error (code "biased" when failed members
        would bias it); "complete" is false while members are still to run.
      responses:
        "200": {description: "analyses (schema/analysis.schema.json)", content: {application/json: {schema: {type: object}}}}
        "404": {$ref: "#/components/responses/Error"}
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer}
  parameters:
    jobId: {name: jobId, in: path, required: true, schema: {type: string, pattern: "^[1-9][0-9]*$"}}
    studyId: {name: studyId, in: path, required: true, schema: {type: string, pattern: "^[1-9][0-9]*$"}}
  responses:
    Error:
      description: an error
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
    Unavailable:
      description: try again after Retry-After seconds (queue full, store unavailable, shutting down)
      headers: {Retry-After: {schema: {type: integer}}}
      content: {application/json: {schema: {$ref: "#/components/schemas/Error"}}}
  schemas:
    Case:
      type: object
      description: A case; see schema/case.schema.json and DESIGN.md.
    StudyStatus:
      type: object
      required: [id, status, progress, members, links]
      properties:
        id: {type: string}
        status: {type: string, enum: [accepted, running, succeeded, failed, dismissed]}
        progress: {type: integer, minimum: 0, maximum: 100}
        members:
          type: object
          properties:
            total: {type: integer}
            accepted: {type: integer}
            running: {type: integer}
            succeeded: {type: integer}
            failed: {type: integer}
            dismissed: {type: integer}
        design: {type: object}
        created: {type: string, format: date-time}
        links: {type: array, items: {$ref: "#/components/schemas/Link"}}
    Link:
      type: object
      required: [href, rel]
      properties:
        href: {type: string}
        rel: {type: string}
        type: {type: string}
    StatusInfo:
      type: object
      required: [id, jobID, status, progress, created, links]
      properties:
        id: {type: string}
        jobID: {type: string}
        processID: {type: string, enum: [woundtract]}
        type: {type: string, enum: [process]}
        status: {type: string, enum: [accepted, running, succeeded, failed, dismissed]}
        progress: {type: integer, minimum: 0, maximum: 100}
        message: {type: string}
        created: {type: string, format: date-time}
        started: {type: string, format: date-time}
        finished: {type: string, format: date-time}
        updated: {type: string, format: date-time}
        case_sha256: {type: string}
        error: {$ref: "#/components/schemas/ErrorBody"}
        links: {type: array, items: {$ref: "#/components/schemas/Link"}}
    ErrorBody:
      type: object
      required: [code, message]
      properties:
        code: {type: string}
        message: {type: string}
        path: {type: string, description: JSON pointer of the offending case field}
    Error:
      type: object
      required: [error]
      properties:
        error: {$ref: "#/components/schemas/ErrorBody"}
