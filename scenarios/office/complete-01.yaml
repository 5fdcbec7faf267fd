format: mllm-search.scenario/1
id: office-complete-01
title: The CEO reviews the quarterly report in her office before the board call
environment: office
schedule_type: complete
start_time: "08:40"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  Find the CEO, Margaret Okafor, a woman in a navy suit with a pearl necklace, and hand her the
  signed supplier contract that the courier just dropped at the front desk.
target:
  name: Margaret Okafor
  appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
  itinerary:
    - {region: executive_office, from: "07:55", to: "09:30", activity: reviewing the quarterly report at her desk, near: desk}
    - {region: conference_room, from: "09:33", to: "10:30", activity: board call, near: chair}
    - {region: executive_office, from: "10:33", to: "12:00", activity: email and calls, near: desk}
user_schedule:
  - "08:00-09:30 reviewing the quarterly report in the Executive Office"
  - "09:30-10:30 board call in the Conference Room"
  - "10:30-12:00 email and calls in the Executive Office"
  - "12:00-13:00 lunch with the leadership team in the Cafeteria"
database:
  - "Conference Room booked 09:30-10:30 by Margaret Okafor: board call (video)."
  - "Badge log 07:52: Margaret Okafor entered through the back entrance."
  - "Cafeteria: breakfast buffet 08:00-09:30, today with fresh pastries."
  - "South Meeting Rooms booked 08:30-09:30 by Daniel Brandt (CFO): budget pre-read with the finance team."
distractors:
  - name: Elena Sousa
    appearance: {role: executive, clothing: navy suit, accessories: [glasses]}
    itinerary:
      - {region: private_offices, from: "08:00", to: "09:25", activity: preparing for the board call, near: desk}
      - {region: conference_room, from: "09:28", to: "10:30", activity: board call, near: chair}
  - name: Grace Kim
    appearance: {role: receptionist, clothing: burgundy cardigan, accessories: [headset]}
    itinerary:
      - {region: reception_area, from: "08:00", to: "12:00", activity: front desk, near: reception desk}
  - name: Daniel Brandt
    appearance: {role: executive, clothing: charcoal suit, accessories: [glasses]}
    itinerary:
      - {region: meeting_rooms_south, from: "08:25", to: "09:30", activity: budget pre-read}
  - name: Tom Reyes
    appearance: {role: employee, clothing: grey sweater}
    itinerary:
      - {region: staff_kitchen, from: "08:20", to: "09:00", activity: making coffee, near: coffee machine}
      - {region: cubicles_west, from: "09:03", to: "12:00", activity: desk work, near: desk}
rationale: >-
  The schedule is complete and true: at 08:40 Margaret is reviewing the quarterly report in the
  Executive Office until 09:30, after the search window. The VP Elena Sousa wears the same navy
  suit but glasses instead of the pearl necklace and sits in the Private Offices next door.
