format: mllm-search.scenario/1
id: office-complete-07
title: The head of finance works on the budget in his private office
environment: office
schedule_type: complete
start_time: "13:30"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  Find David Chen, the head of finance, a man in a beige sweater with glasses, and bring him the
  invoices that need his signature.
target:
  name: David Chen
  appearance: {role: manager, clothing: beige sweater, accessories: [glasses]}
  itinerary:
    - {region: cafeteria, from: "12:00", to: "12:55", activity: lunch, near: table}
    - {region: private_offices, from: "13:00", to: "15:00", activity: budget work, near: desk}
    - {region: conference_room, from: "15:05", to: "16:00", activity: finance meeting, near: chair}
user_schedule:
  - "09:00-12:00 month-end close at his desk in the Private Offices"
  - "12:00-13:00 lunch in the Cafeteria"
  - "13:00-15:00 budget work in his office in the Private Offices"
  - "15:00-16:00 finance meeting in the Conference Room"
database:
  - "Office allocation: David Chen, Private Offices (west office, with the mini fridge)."
  - "Conference Room booked 15:00-16:00 by David Chen: quarterly finance meeting."
  - "Central Meeting Rooms booked 13:00-14:30 by Anna Weber (finance): invoice training."
  - "Lost and found at the Reception Area: a blue umbrella."
distractors:
  - name: Anna Weber
    appearance: {role: employee, clothing: beige sweater, accessories: [glasses]}
    itinerary:
      - {region: meeting_rooms_central, from: "13:00", to: "14:30", activity: invoice training, near: table}
  - name: Henrik Olsen
    appearance: {role: manager, clothing: beige sweater}
    itinerary:
      - {region: cubicles_east, from: "12:30", to: "16:00", activity: desk work, near: desk}
  - name: Grace Kim
    appearance: {role: receptionist, clothing: burgundy cardigan, accessories: [headset]}
    itinerary:
      - {region: reception_area, from: "12:00", to: "17:00", activity: front desk, near: reception desk}
rationale: >-
  The complete schedule has David in his Private Offices room 13:00-15:00. Henrik Olsen is a
  manager in the same beige sweater without glasses (East Cubicles); the finance colleague Anna
  Weber looks like him too but is at her training in the Central Meeting Rooms.
