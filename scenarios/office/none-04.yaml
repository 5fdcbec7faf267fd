format: mllm-search.scenario/1
id: office-none-04
title: An interview candidate is already with the panel
environment: office
schedule_type: none
start_time: "15:40"
time_limit_min: 45
robot_start: {region: conference_room}
query: >-
  Find the job candidate Alice Dupont, a woman in a grey blazer carrying a black folder, and give
  her the printed case study for her interview.
target:
  name: Alice Dupont
  appearance: {role: visitor, clothing: grey blazer, accessories: [black folder]}
  itinerary:
    - {region: reception_area, from: "15:15", to: "15:27", activity: waiting, near: sofa}
    - {region: meeting_rooms_south, from: "15:31", to: "16:30", activity: interview with the panel}
    - {region: reception_area, from: "16:35", to: "16:45", activity: signing out, near: reception desk}
database:
  - "Visitor log 15:15: Alice Dupont, interview candidate, host Aisha Rahman (HR)."
  - "South Meeting Rooms booked 15:30-16:30 by Aisha Rahman: interview panel for the data analyst role."
  - "HR: candidates wait in the Reception Area until the panel collects them."
  - "15:28 Front desk: Aisha Rahman collected her candidate."
  - "Central Meeting Rooms booked 15:00-16:00 by Lena Fischer: product review."
distractors:
  - name: Aisha Rahman
    appearance: {role: manager, clothing: green cardigan, accessories: [headscarf, clipboard]}
    itinerary:
      - {region: meeting_rooms_south, from: "15:31", to: "16:30", activity: interview panel}
  - name: Clara Jung
    appearance: {role: visitor, clothing: grey blazer}
    itinerary:
      - {region: reception_area, from: "15:30", to: "16:20", activity: waiting for a meeting, near: sofa}
  - name: Lena Fischer
    appearance: {role: manager, clothing: mint green blouse, accessories: [laptop]}
    itinerary:
      - {region: meeting_rooms_central, from: "15:00", to: "16:00", activity: product review, near: table}
  - name: Henrik Olsen
    appearance: {role: manager, clothing: grey blazer, accessories: [black folder]}
    itinerary:
      - {region: meeting_rooms_south, from: "15:31", to: "16:30", activity: interview panel}
rationale: >-
  A candidate has no schedule. She signed in at 15:15, her interview is booked 15:30-16:30 in the
  South Meeting Rooms, and the front desk saw her host collect her at 15:28, so at 15:40 she is
  most likely in the South Meeting Rooms; the Reception Area (where candidates wait) is the
  fallback. Clara Jung waiting in the Reception Area wears the same grey blazer without the
  folder; Henrik Olsen on the panel has a grey blazer and a folder but is a manager.
