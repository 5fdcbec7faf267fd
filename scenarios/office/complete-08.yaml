format: mllm-search.scenario/1
id: office-complete-08
title: The HR manager interviews a candidate, then joins the HR sync
environment: office
schedule_type: complete
start_time: "14:40"
time_limit_min: 45
robot_start: {region: conference_room}
query: >-
  Find Aisha Rahman, the HR manager in a green cardigan with a headscarf and a clipboard, and
  give her the signed offer letter for the new hire.
target:
  name: Aisha Rahman
  appearance: {role: manager, clothing: green cardigan, accessories: [headscarf, clipboard]}
  itinerary:
    - {region: meeting_rooms_south, from: "13:55", to: "15:00", activity: interviewing a candidate}
    - {region: meeting_rooms_central, from: "15:04", to: "16:00", activity: HR team sync, near: table}
    - {region: cubicles_east, from: "16:04", to: "17:30", activity: desk work, near: desk}
user_schedule:
  - "09:00-12:00 desk work in the East Cubicles"
  - "12:00-13:00 lunch"
  - "13:00-14:00 interview preparation at her desk in the East Cubicles"
  - "14:00-15:00 interview with a candidate in the South Meeting Rooms"
  - "15:00-16:00 HR team sync in the Central Meeting Rooms"
database:
  - "South Meeting Rooms booked 14:00-15:00 by Aisha Rahman: interview (candidate: Paul Meyer)."
  - "Central Meeting Rooms booked 15:00-16:00 by Aisha Rahman: weekly HR sync."
  - "Visitor log 13:50: Paul Meyer (candidate) signed in, host Aisha Rahman."
  - "Cafeteria: the dishwasher is being repaired until 15:00."
distractors:
  - name: Fatima Nouri
    appearance: {role: manager, clothing: green cardigan, accessories: [headscarf]}
    itinerary:
      - {region: cubicles_east, from: "14:00", to: "15:00", activity: desk work, near: desk}
      - {region: meeting_rooms_central, from: "15:03", to: "16:00", activity: HR team sync, near: chair}
  - name: Paul Meyer
    appearance: {role: visitor, clothing: dark suit}
    itinerary:
      - {region: meeting_rooms_south, from: "14:00", to: "15:00", activity: interview}
      - {region: reception_area, from: "15:05", to: "15:20", activity: signing out, near: reception desk}
  - name: Kofi Mensah
    appearance: {role: employee, clothing: orange t-shirt}
    itinerary:
      - {region: conference_room, from: "14:00", to: "15:30", activity: team meeting, near: chair}
rationale: >-
  The complete schedule and the bookings put Aisha in the South Meeting Rooms with the candidate
  until 15:00 and then in the Central Meeting Rooms for the HR sync. From the Conference Room the
  robot may meet her on her way or in the sync. Fatima Nouri wears the same green cardigan and
  headscarf but carries no clipboard.
